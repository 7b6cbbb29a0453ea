# Paper-scale parameters for `python -m topotrack reproduce 07`, and the figures the notebook writes.
parameters:
  seed: 20261227
  n_jobs: 2
  backend: joblib
  trackers: [kinematic, behavior, oracle]
  lead_times: [25, 40, 60, 90]
  sigma_urad: [250, 550]
  n_trials: 100
  evidence_scenarios: 100
  goal_sigma_urad: 550
  n_boot: 2000
figures:
  - observation_time
