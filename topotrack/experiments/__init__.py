"""The studies the notebooks run, returning plain results (lists of dict records), no plotting.

- :mod:`~topotrack.experiments.splits`: one held-out test set, repeated training subsets;
- :mod:`~topotrack.experiments.evaluation`: fit and score every model on every subset;
- :mod:`~topotrack.experiments.learning_curves`: the paper's learning curves on binned diagrams;
- :mod:`~topotrack.experiments.baselines`: summary statistics and persistence images;
- :mod:`~topotrack.experiments.calibration`: reliability curves.

Records convert to a table with ``pandas.DataFrame(records)``.
"""

from topotrack.experiments.baselines import (
    PersistenceImages,
    baseline_curves,
    scaled_logistic,
    summary_statistics,
)
from topotrack.experiments.calibration import reliability_curves
from topotrack.experiments.evaluation import evaluate, log_posterior, summarize, wilson_interval
from topotrack.experiments.learning_curves import (
    BEHAVIOR_KINDS,
    BinnedFeatures,
    behavior_diagrams,
    best_errors,
    learning_curves,
)
from topotrack.experiments.splits import HeldOutSplits, held_out_splits

__all__ = [
    "BEHAVIOR_KINDS",
    "BinnedFeatures",
    "HeldOutSplits",
    "PersistenceImages",
    "baseline_curves",
    "behavior_diagrams",
    "best_errors",
    "evaluate",
    "held_out_splits",
    "learning_curves",
    "log_posterior",
    "reliability_curves",
    "scaled_logistic",
    "summarize",
    "summary_statistics",
    "wilson_interval",
]
