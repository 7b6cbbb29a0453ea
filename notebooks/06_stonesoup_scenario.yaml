# Paper-scale parameters for `python -m topotrack reproduce 06`, and the figures the notebook writes.
parameters:
  n_trials: 40
  seed: 2
  sigma: 1.5
  detection_probability: 0.9
  clutter_rate: 2.0
  motion_noise: 3.0
  confirmed_misses: 40
figures:
  - ss_scenario
  - ss_scores
