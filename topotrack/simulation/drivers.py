"""Driver types: per-vehicle Krauss car-following and lane-change parameters.

Each vehicle draws its own parameters from the ranges of its class, so no two
drivers of a class are alike. Two designs (:data:`DRIVER_VARIANTS`): the
shipped one (:data:`DRIVER_CLASSES`), whose classes overlap only in the
maximum speed, and the overlap one (:data:`OVERLAP_DRIVER_CLASSES`), in which
every parameter's class laws overlap, so that no single parameter gives the
class away.
"""

import re

import numpy as np

from topotrack._validation import (
    ParameterError,
    check_bool,
    check_generator,
    check_positive,
    check_real,
)

__all__ = [
    "DRIVER_CLASSES",
    "DRIVER_PARAM_NAMES",
    "DRIVER_VARIANTS",
    "OVERLAP_DRIVER_CLASSES",
    "CLASS_NAMES",
    "draw_driver_params",
    "vtype_xml",
]

CLASS_NAMES = ("normal", "aggressive")
"""Class labels: index 0 normal, 1 aggressive (the speeder of the tracker scenario)."""

# Each parameter: ("uniform", low, high) or ("normal", mean, sd, low, high), the normal truncated
# to [low, high] by rejection (redrawn, never clipped).
DRIVER_CLASSES = {
    "normal": {
        "speedFactor": ("normal", 1.00, 0.08, 0.80, 1.20),
        "accel": ("uniform", 1.8, 2.6),
        "decel": ("uniform", 3.0, 4.0),
        "sigma": ("uniform", 0.2, 0.4),
        "tau": ("uniform", 1.2, 1.8),
        "minGap": ("uniform", 2.5, 3.0),
        "lcSpeedGain": ("uniform", 0.5, 1.0),
        "lcAssertive": ("uniform", 0.8, 1.2),
    },
    "aggressive": {
        "speedFactor": ("normal", 1.15, 0.08, 0.95, 1.35),
        "accel": ("uniform", 3.5, 4.5),
        "decel": ("uniform", 5.5, 7.0),
        "sigma": ("uniform", 0.6, 0.9),
        "tau": ("uniform", 0.6, 0.9),
        "minGap": ("uniform", 1.0, 1.5),
        "lcSpeedGain": ("uniform", 3.0, 5.0),
        "lcAssertive": ("uniform", 2.0, 3.0),
    },
}
"""The two driver classes: each SUMO vType attribute and the law it is drawn from.

``speedFactor`` multiplies the speed limit (the driver's desired speed);
``accel`` / ``decel`` (m/s^2) the comfortable maxima; ``sigma`` Krauss's
driver imperfection in [0, 1]; ``tau`` (s) the desired time headway;
``minGap`` (m) the standstill gap; ``lcSpeedGain`` and ``lcAssertive`` the
LC2013 lane-changer's eagerness to overtake and to accept small gaps. The
speed factors overlap on purpose (about 1.075 separates them with roughly 17 %
error), so the maximum speed alone does not classify well; the shape of the
speed signal (acceleration, braking, dawdling noise, headway) carries the rest.
"""

OVERLAP_DRIVER_CLASSES = {
    "normal": {
        "speedFactor": ("uniform", 0.90, 1.10),
        "accel": ("uniform", 1.8, 3.4),
        "decel": ("uniform", 3.0, 5.0),
        "sigma": ("uniform", 0.2, 0.6),
        "tau": ("uniform", 1.0, 1.6),
        "minGap": ("uniform", 2.0, 3.0),
        "lcSpeedGain": ("uniform", 0.5, 2.5),
        "lcAssertive": ("uniform", 0.8, 1.8),
    },
    "aggressive": {
        "speedFactor": ("uniform", 1.00, 1.20),
        "accel": ("uniform", 2.6, 4.2),
        "decel": ("uniform", 4.0, 6.0),
        "sigma": ("uniform", 0.4, 0.8),
        "tau": ("uniform", 0.7, 1.3),
        "minGap": ("uniform", 1.5, 2.5),
        "lcSpeedGain": ("uniform", 1.5, 3.5),
        "lcAssertive": ("uniform", 1.3, 2.3),
    },
}
r"""The overlap design: every parameter's two class laws overlap by half their width.

For each parameter both classes draw from uniform laws of the same width
:math:`w`, the aggressive one shifted by :math:`w/2` (up, or down for
``tau`` and ``minGap``, where aggressive drivers keep shorter headways and
gaps). For two such laws the best single threshold :math:`c` (anywhere in the
overlap) errs with probability

.. math::

    \tfrac12 P_{normal}(x > c) + \tfrac12 P_{aggressive}(x \le c) = \tfrac14,

so by design no single SUMO parameter classifies better than 75 %; on the
1000 drawn drivers of the data set the best in-sample threshold errs at least
15 % for every parameter (tested). Together the parameters still separate the
classes (each one shifts the mean by :math:`\sqrt3 \approx 1.7` standard
deviations), but only a classifier that reads several of their effects on the
path at once can do so. All ranges stay inside SUMO's rules: ``sigma`` in
[0, 1], ``tau`` above the 0.5 s step, ``decel`` below ``emergencyDecel``.
"""

DRIVER_VARIANTS = {"shipped": DRIVER_CLASSES, "overlap": OVERLAP_DRIVER_CLASSES}
"""The driver designs by data-set variant name."""

DRIVER_PARAM_NAMES = tuple(DRIVER_CLASSES["normal"])
"""Field names of the structured array returned by :func:`draw_driver_params`."""

EMERGENCY_DECEL = 9.0
"""``emergencyDecel`` (m/s^2) of every driver: the physical braking limit."""

SIGMA_STEP = 0.5
"""``sigmaStep`` (s) of every driver: Krauss's dawdling noise is redrawn this often.

SUMO's default is the step length, which would make the noise (and so the
speed signal's shape) depend on the simulation step; fixing it keeps the
behavior data set (0.5 s steps) and the intersection trials (0.1 s steps)
statistically alike."""


def _check_classes(classes):
    if not isinstance(classes, dict) or set(classes) != set(CLASS_NAMES):
        raise ValueError(f"classes must be a dict with exactly the keys {CLASS_NAMES}, "
                         f"got {classes!r}")  # fmt: skip
    for cls, laws in classes.items():
        if not isinstance(laws, dict) or tuple(laws) != DRIVER_PARAM_NAMES:
            raise ValueError(f"classes[{cls!r}] must give the laws of {DRIVER_PARAM_NAMES} in "
                             f"that order, got {laws!r}")  # fmt: skip
        for name, law in laws.items():
            ok = (len(law) == 3 and law[0] == "uniform" and law[1] < law[2]) or (
                len(law) == 5 and law[0] == "normal" and law[2] > 0 and law[3] < law[4])
            if not ok:
                raise ValueError(f"classes[{cls!r}][{name!r}] must be ('uniform', low, high) "
                                 f"or ('normal', mean, sd, low, high), got {law!r}")  # fmt: skip


def _draw(rng, law, n):
    if law[0] == "uniform":
        return rng.uniform(law[1], law[2], size=n)
    _, mean, sd, low, high = law
    out = np.empty(n)
    todo = np.arange(n)
    while todo.size:
        x = rng.normal(mean, sd, size=todo.size)
        ok = (x >= low) & (x <= high)
        out[todo[ok]] = x[ok]
        todo = todo[~ok]
    return out


def draw_driver_params(rng, target, classes=None):
    """Draw one parameter set per vehicle from its class's laws.

    Parameters
    ----------
    rng : numpy.random.Generator
        The only source of randomness.
    target : (n,) array-like of int
        Class of each vehicle, 0 normal, 1 aggressive.
    classes : dict, default=None
        The laws, shaped like :data:`DRIVER_CLASSES` (one entry per class of
        :data:`CLASS_NAMES`, each with every name of
        :data:`DRIVER_PARAM_NAMES`); ``None`` means :data:`DRIVER_CLASSES`.

    Returns
    -------
    numpy.ndarray
        Structured array of shape (n,), one float64 field per name in
        :data:`DRIVER_PARAM_NAMES`. For each class the parameters are drawn
        parameter by parameter, over all vehicles of that class at once, in
        the order of :data:`DRIVER_PARAM_NAMES`.

    Examples
    --------
    >>> import numpy as np
    >>> p = draw_driver_params(np.random.default_rng(0), [0, 1, 1])
    >>> p.dtype.names[:3]
    ('speedFactor', 'accel', 'decel')
    >>> bool(p["accel"][0] < 2.6 < 3.5 < p["accel"][1])
    True
    """
    check_generator(rng)
    target = np.asarray(target)
    if target.ndim != 1 or not np.isin(target, (0, 1)).all():
        raise ValueError(f"target must be a 1-D array of 0/1 labels, got {target!r}")
    classes = DRIVER_CLASSES if classes is None else classes
    _check_classes(classes)
    out = np.zeros(target.size, dtype=[(name, "f8") for name in DRIVER_PARAM_NAMES])
    for label, cls in enumerate(CLASS_NAMES):
        idx = np.flatnonzero(target == label)
        for name, law in classes[cls].items():
            out[name][idx] = _draw(rng, law, idx.size)
    return out


_SUMO_ID = re.compile(r"[A-Za-z0-9_.:-]+")


def vtype_xml(type_id, params, *, lane_change=True, sigma_step=SIGMA_STEP):
    """The SUMO ``<vType>`` element of one driver (a row of :func:`draw_driver_params`).

    Krauss car following, the speed factor exact (``speedDev="0"``: the
    variation is already in the drawn value), ``emergencyDecel`` fixed at
    :data:`EMERGENCY_DECEL`, the noise redrawn every ``sigma_step`` seconds
    (a multiple of the step length). With ``lane_change=False`` the LC
    attributes are left at SUMO's defaults.

    Examples
    --------
    >>> import numpy as np
    >>> p = draw_driver_params(np.random.default_rng(0), [0])
    >>> vtype_xml("t0", p[0]).startswith('<vType id="t0" carFollowModel="Krauss"')
    True
    """
    if not isinstance(type_id, str) or not _SUMO_ID.fullmatch(type_id):
        raise ParameterError(f"type_id must be a SUMO id of letters, digits and _ . : - (it is "
                             f"written into an XML attribute), got {type_id!r}")  # fmt: skip
    lane_change = check_bool(lane_change, "lane_change")
    attrs = [
        f'id="{type_id}"',
        'carFollowModel="Krauss"',
        'speedDev="0"',
        f'emergencyDecel="{EMERGENCY_DECEL!r}"',
        f'sigmaStep="{check_positive(sigma_step, "sigma_step")!r}"',
    ]
    for name in DRIVER_PARAM_NAMES:
        if not lane_change and name.startswith("lc"):
            continue
        try:
            value = params[name]
        except (KeyError, ValueError, IndexError, TypeError) as err:
            raise ParameterError(f"params must hold the driver parameter {name!r} (a row of "
                                 f"draw_driver_params), got {type(params).__name__}") from err
        attrs.append(f'{name}="{check_real(value, f"params[{name!r}]")!r}"')
    return "<vType " + " ".join(attrs) + "/>"
