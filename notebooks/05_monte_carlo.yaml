# Paper-scale parameters for `python -m topotrack reproduce 05`, and the figures the notebook writes.
parameters:
  seed: 0
  n_jobs: 2
  backend: joblib
  trackers: [kinematic, behavior]
  levels_urad: [50, 75, 110, 170, 250, 370, 550, 800]
  n_trials: 100
  threshold: 0.9
  table_thresholds: [0.9, 0.7]
  n_boot: 2000
  sweep_sigma_urad: 300
  clutter_rates: [0.5, 2.0, 4.0, 8.0]
  v_refs: [1.0, 2.0, 3.0, 4.5]
  sweep_trials: 40
figures:
  - fig26
  - mc_paired_difference
  - mc_sweeps
