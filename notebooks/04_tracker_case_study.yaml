# Paper-scale parameters for `python -m topotrack reproduce 04`, and the figures the notebook writes.
parameters:
  seed: 0
  n_case_seeds: 40
  sigma_angle: 3.0e-4
  ablation_sigma: 3.0e-4
  n_ablation_seeds: 36
  n_evidence_scenarios: 300
  n_jobs: 2
figures:
  - fig20
  - fig21
  - fig22
  - fig23
  - fig24
  - fig25
