# Paper-scale parameters for `python -m topotrack reproduce 03`, and the figures the notebook writes.
parameters:
  seed: 0
  n_jobs: 2
  n_paths: 1000
  n_runs: 25
  lengths: [5, 10, 15, 20, 25, 30]
  curve_lengths: [5, 10, 15, 20, 25, 30, 45, 60, 90, 120, 180, 359]
figures:
  - LRerr
  - Perr
  - Merr
  - window_spread
  - window_error_curve
