"""The stability experiment of the persistence tutorial.

The stability theorem (Cohen-Steiner, Edelsbrunner and Harer 2007) bounds the
bottleneck distance between the diagrams of two functions by the sup-norm of
their difference,

.. math:: d_B(D_0(f), D_0(g)) \\le \\lVert f - g \\rVert_\\infty .

:func:`stability_curve` measures both sides for noisy copies
:math:`g = f + \\varepsilon` of one function, with the 2-Wasserstein distance
beside them (for which no such bound with constant 1 holds in general: it grows
with the number of small noise features).
"""

from __future__ import annotations

import numpy as np

from topotrack._validation import check_integer, check_seed
from topotrack.distances import bottleneck, wasserstein
from topotrack.persistence import sublevel_diagram

__all__ = ["stability_curve"]


def stability_curve(values, noise_levels, *, n_trials=5, seed=0, p=2):
    """Diagram distances between ``values`` and Gaussian-noisy copies of it.

    Parameters
    ----------
    values : (n,) array-like
        The function's samples.
    noise_levels : sequence of float
        Standard deviations of the added Gaussian noise (>= 0), in the units of ``values``.
    n_trials : int, default=5
        Noisy copies per level.
    seed : int, default=0
        Seed of the noise; the same seed gives the same table.
    p : float, default=2
        Order of the Wasserstein distance.

    Returns
    -------
    dict of str to ndarray
        ``noise`` (the level of each copy), ``sup_norm`` (:math:`\\lVert f-g\\rVert_\\infty`),
        ``bottleneck`` and ``wasserstein``, each of length ``len(noise_levels) * n_trials``.

    Examples
    --------
    >>> t = stability_curve(np.sin(np.linspace(0, 6, 50)), [0.1], n_trials=3, seed=1)
    >>> bool(np.all(t["bottleneck"] <= t["sup_norm"] + 1e-12))
    True
    """
    values = np.asarray(values, dtype=float)
    levels = np.asarray(noise_levels, dtype=float)
    if levels.ndim != 1 or levels.size == 0:
        raise ValueError(f"noise_levels must be a non-empty 1-D sequence, got {noise_levels!r}")
    if not np.all(np.isfinite(levels)) or np.any(levels < 0):
        raise ValueError(f"noise_levels must be finite and >= 0, got {noise_levels!r}")
    check_integer(n_trials, "n_trials", minimum=1)
    rng = np.random.default_rng(check_seed(seed))
    clean = sublevel_diagram(values, augmented=False)
    rows = []
    for level in levels:
        for _ in range(n_trials):
            noisy = values + rng.normal(0.0, level, size=values.shape)
            diagram = sublevel_diagram(noisy, augmented=False)
            rows.append(
                (
                    level,
                    float(np.max(np.abs(noisy - values))),
                    bottleneck(clean, diagram),
                    wasserstein(clean, diagram, p=p),
                )
            )
    table = np.array(rows, dtype=float)
    return {
        "noise": table[:, 0],
        "sup_norm": table[:, 1],
        "bottleneck": table[:, 2],
        "wasserstein": table[:, 3],
    }
