# Paper-scale parameters for `python -m topotrack reproduce 01`, and the figures the notebook writes.
parameters:
  seed: 0
  n_samples: 361
  noise_sigma: 0.5
  noise_levels: [0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0]
  n_trials: 20
  r_v: 10
  r_h: 10
  alpha0: 55.0
  alpha1: 70.0
  beta: 8.0
figures:
  - speeds
  - diagrams
  - noise
  - stability_bound
  - augmented
  - transform
  - binned
