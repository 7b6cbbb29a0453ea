"""The studies the notebooks run, returning plain results (lists of dict records), no plotting.

- :mod:`~topotrack.experiments.splits`: one held-out test set, repeated training subsets;
- :mod:`~topotrack.experiments.evaluation`: fit and score every model on every subset;
- :mod:`~topotrack.experiments.learning_curves`: the paper's learning curves on binned diagrams;
- :mod:`~topotrack.experiments.baselines`: summary statistics and persistence images;
- :mod:`~topotrack.experiments.calibration`: reliability curves;
- :mod:`~topotrack.experiments.binning`: choosing the bin partition by cross-validation;
- :mod:`~topotrack.experiments.windows`: the window-length invariance grid;
- :mod:`~topotrack.experiments.stability`: diagram distances against sup-norm noise;
- :mod:`~topotrack.experiments.scenario`: the paper's sensor, motion models and trackers;
- :mod:`~topotrack.experiments.behavior_training`: the tracker's behavior classifiers, trained
  on the estimates of the tracker's own filter;
- :mod:`~topotrack.experiments.intersection_trial`: one intersection trial, paired trackers;
- :mod:`~topotrack.experiments.ablation`: behavior-term variants on paired trials;
- :mod:`~topotrack.experiments.sweep`: a trial over a grid of parameters and seeds, on serial,
  joblib or Dask backends, cached;
- :mod:`~topotrack.experiments.statistics`: Wilson, McNemar, Newcombe, threshold crossings;
- :mod:`~topotrack.experiments.association_study`: the fig26 study and its sweeps;
- :mod:`~topotrack.experiments.oracle`: the behavior term told the true labels at green (a
  ceiling, it reads the truth);
- :mod:`~topotrack.experiments.observation_time`: success against the observation time before
  the light (beyond the paper).

Records convert to a table with ``pandas.DataFrame(records)``.
"""

from topotrack.experiments.ablation import ablation_table, run_ablation
from topotrack.experiments.association_study import (
    clutter_sweep,
    detection_sweep,
    noise_sweep,
)
from topotrack.experiments.baselines import (
    PersistenceImages,
    baseline_curves,
    scaled_logistic,
    summary_statistics,
)
from topotrack.experiments.binning import best_partitions, binning_study, lifetime_contrast
from topotrack.experiments.calibration import reliability_curves
from topotrack.experiments.evaluation import evaluate, log_posterior, summarize
from topotrack.experiments.intersection_trial import run_intersection_trial
from topotrack.experiments.learning_curves import (
    BEHAVIOR_KINDS,
    BinnedFeatures,
    behavior_diagrams,
    best_errors,
    learning_curves,
)
from topotrack.experiments.splits import HeldOutSplits, held_out_splits
from topotrack.experiments.stability import stability_curve
from topotrack.experiments.statistics import (
    mcnemar_exact,
    newcombe_paired_interval,
    paired_comparison,
    summarize_trials,
    threshold_crossing,
    wilson_interval,
)
from topotrack.experiments.sweep import monte_carlo, table_digest, trial_seeds
from topotrack.experiments.windows import (
    LONG_LENGTHS,
    PAPER_LENGTHS,
    ErrorGrid,
    error_grid,
    random_windows,
    summarize_windows,
    window_diagrams,
    window_length_curve,
    window_length_grid,
)

__all__ = [
    "BEHAVIOR_KINDS",
    "LONG_LENGTHS",
    "PAPER_LENGTHS",
    "BinnedFeatures",
    "ErrorGrid",
    "HeldOutSplits",
    "PersistenceImages",
    "ablation_table",
    "baseline_curves",
    "error_grid",
    "random_windows",
    "stability_curve",
    "summarize_windows",
    "window_diagrams",
    "window_length_curve",
    "window_length_grid",
    "behavior_diagrams",
    "best_partitions",
    "clutter_sweep",
    "detection_sweep",
    "binning_study",
    "lifetime_contrast",
    "best_errors",
    "evaluate",
    "held_out_splits",
    "learning_curves",
    "log_posterior",
    "mcnemar_exact",
    "monte_carlo",
    "noise_sweep",
    "newcombe_paired_interval",
    "paired_comparison",
    "reliability_curves",
    "run_ablation",
    "run_intersection_trial",
    "scaled_logistic",
    "summarize",
    "summarize_trials",
    "table_digest",
    "threshold_crossing",
    "trial_seeds",
    "summary_statistics",
    "wilson_interval",
]
