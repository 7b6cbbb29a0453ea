"""The stability experiment of the persistence tutorial.

The stability theorem (Cohen-Steiner, Edelsbrunner and Harer 2007) bounds the
bottleneck distance between the diagrams of two functions by the sup-norm of
their difference,

.. math:: d_B(D_0(f), D_0(g)) \\le \\lVert f - g \\rVert_\\infty .

:func:`noisy_copy` is one such copy with its diagrams and the optimal matching (the
tutorial's figure ``noise``); :func:`stability_curve` measures both sides for noisy copies
:math:`g = f + \\varepsilon` of one function, with the 2-Wasserstein distance
beside them (for which no such bound with constant 1 holds in general: it grows
with the number of small noise features).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from topotrack._validation import check_array, check_integer, check_real, check_seed
from topotrack.distances import bottleneck, wasserstein
from topotrack.persistence import sublevel_diagram

__all__ = ["NoisyCopy", "noisy_copy", "stability_curve"]


class NoisyCopy(NamedTuple):
    """A function's noisy copy and what the stability theorem compares (:func:`noisy_copy`)."""

    noise: float
    """Standard deviation of the added noise."""
    noisy: np.ndarray
    """:math:`g = f + \\varepsilon`."""
    diagram: np.ndarray
    """:math:`D_0(f)`, ordinary (not augmented)."""
    noisy_diagram: np.ndarray
    """:math:`D_0(g)`."""
    bottleneck: float
    """:math:`d_B(D_0(f), D_0(g))`."""
    matching: np.ndarray
    """The optimal matching, ``(K, 3)`` rows ``[i, j, d]`` (-1: the diagonal)."""
    sup_norm: float
    """:math:`\\lVert f - g \\rVert_\\infty`, the theorem's bound on ``bottleneck``."""


def noisy_copy(values, noise, *, seed=0):
    """One Gaussian-noisy copy :math:`g = f + \\varepsilon` and both sides of the theorem.

    :math:`\\varepsilon_i \\sim N(0, \\sigma^2)` independently, :math:`\\sigma` = ``noise``,
    drawn from ``numpy.random.default_rng(seed)``: the same seed gives the same noise pattern
    at every level, scaled (``noise=0`` gives :math:`g = f`). The diagrams are the ordinary
    ones (critical pairs; the essential class paired with the maximum).

    Returns
    -------
    NoisyCopy

    Examples
    --------
    >>> c = noisy_copy(np.sin(np.linspace(0, 6, 50)), 0.1, seed=1)
    >>> bool(c.bottleneck <= c.sup_norm), c.matching.shape[1]
    (True, 3)
    """
    values = np.asarray(values, dtype=float)
    noise = check_real(noise, "noise", minimum=0.0)
    rng = np.random.default_rng(check_seed(seed))
    noisy = values + rng.normal(0.0, noise, size=values.shape)
    d_f, d_g = (sublevel_diagram(h, augmented=False) for h in (values, noisy))
    distance, matching = bottleneck(d_f, d_g, matching=True)
    return NoisyCopy(noise=float(noise), noisy=noisy, diagram=d_f, noisy_diagram=d_g,
                     bottleneck=float(distance), matching=matching,
                     sup_norm=float(np.max(np.abs(values - noisy))))  # fmt: skip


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
    values = check_array(values, "values", ndim=1, min_size=1)
    levels = check_array(noise_levels, "noise_levels", allow_nan=True, allow_inf=True)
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
