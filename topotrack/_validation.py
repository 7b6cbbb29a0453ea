"""Argument checks shared by every module, so each rule is worded the same way everywhere.

Every check returns the value it accepted (as a plain ``int``, ``float``, ``bool`` or a
float64 array) and otherwise raises :class:`ParameterError` with one wording,

    ``<name> must be <rule>, got <value>``

naming the argument, the rule and what it received. Nothing is coerced silently: a bool is
not a number, a string is not a number (``"3"`` is refused, not read as 3), an object,
string or bool array is refused instead of being cast to float, and NaN or infinity is
refused unless the check is told that it belongs.

Examples
--------
>>> check_real(0.5, "weight", minimum=0.0, maximum=1.0)
0.5
>>> check_real("3", "clutter_rate", minimum=0.0, open_minimum=True)
Traceback (most recent call last):
...
topotrack._validation.ParameterError: clutter_rate must be a finite number > 0, got str '3'
"""

from __future__ import annotations

import functools
import math
import numbers
import os
from collections.abc import Mapping
from pathlib import Path

import numpy as np

__all__ = [
    "ParameterError",
    "check_array",
    "check_bool",
    "check_generator",
    "check_increasing",
    "check_instance",
    "check_node",
    "check_integer",
    "check_integer_array",
    "check_json",
    "check_labels",
    "check_n_jobs",
    "check_path",
    "check_positive",
    "check_probability",
    "check_real",
    "check_record",
    "check_records",
    "check_seed",
    "check_spd",
    "check_table",
    "check_triangular",
]


class ParameterError(ValueError, TypeError):
    """An argument of the wrong type or value.

    A subclass of both ``ValueError`` and ``TypeError`` (as scikit-learn's
    ``InvalidParameterError`` is), so callers may catch either.
    """


def _got(value):
    """How a refused value is shown: its type for non-numbers, then its repr (cut at 60)."""
    text = repr(value)
    if len(text) > 60:
        text = text[:57] + "..."
    if isinstance(value, (bool, np.bool_, str, bytes)) or not isinstance(
        value, (numbers.Number, np.ndarray)
    ):
        return f"{type(value).__name__} {text}"
    return text


def _bounds(minimum, maximum, open_minimum, open_maximum):
    """The rule of a range in words: ``> 0``, ``>= 1``, ``in [0, 1]``, ``in (0, 1)``..."""
    if minimum is not None and maximum is not None:
        return (f"in {'(' if open_minimum else '['}{minimum:g}, "
                f"{maximum:g}{')' if open_maximum else ']'}")  # fmt: skip
    if minimum is not None:
        return f"{'>' if open_minimum else '>='} {minimum:g}"
    if maximum is not None:
        return f"{'<' if open_maximum else '<='} {maximum:g}"
    return ""


def _in_range(x, minimum, maximum, open_minimum, open_maximum):
    """Whether every entry of ``x`` (NaN never) lies in the range."""
    ok = np.ones(np.shape(x), dtype=bool)
    if minimum is not None:
        ok &= (x > minimum) if open_minimum else (x >= minimum)
    if maximum is not None:
        ok &= (x < maximum) if open_maximum else (x <= maximum)
    return ok


def check_integer(value, name, *, minimum=None, maximum=None):
    """Return ``value`` as an ``int`` if it is an integer (not a bool) in the range.

    Raises
    ------
    ParameterError
        Naming the argument, the rule and what it got.

    Examples
    --------
    >>> check_integer(3, "n_runs", minimum=1)
    3
    >>> check_integer(0, "n_runs", minimum=1)
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: n_runs must be an integer >= 1, got 0
    >>> check_integer(2.5, "max_hypotheses", minimum=1)
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: max_hypotheses must be an integer >= 1, got float 2.5
    """
    rule = " ".join(filter(None, ["an integer", _bounds(minimum, maximum, False, False)]))
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise ParameterError(f"{name} must be {rule}, got {type(value).__name__} {value!r}")
    if (minimum is not None and value < minimum) or (maximum is not None and value > maximum):
        raise ParameterError(f"{name} must be {rule}, got {int(value)!r}")
    return int(value)


def check_real(value, name, *, minimum=None, maximum=None, open_minimum=False,
               open_maximum=False, allow_inf=False, allow_nan=False):
    """Return ``value`` as a ``float`` if it is a real number (not a bool or str) in the range.

    NaN and infinity are refused unless ``allow_nan`` / ``allow_inf`` (an infinite value
    must still satisfy the range: ``allow_inf`` with ``minimum=0`` accepts ``inf``, not
    ``-inf``).

    Examples
    --------
    >>> check_real(2, "v_ref", minimum=0.0, open_minimum=True)
    2.0
    >>> check_real(float("inf"), "birth_rate", minimum=0.0, open_minimum=True)
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: birth_rate must be a finite number > 0, got inf
    >>> check_real(True, "sigma", minimum=0.0)
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: sigma must be a finite number >= 0, got bool True
    >>> check_real(float("inf"), "max_time", allow_inf=True)
    inf
    """
    # the rule is worded only for an error: the check of a valid value is a few comparisons
    # (it runs on every scan of a tracker)
    def refuse(got):
        kind = "a number" if allow_inf else "a finite number"
        rule = " ".join(filter(None, [kind, _bounds(minimum, maximum, open_minimum,
                                                    open_maximum)]))
        raise ParameterError(f"{name} must be {rule}, got {got}")

    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        refuse(_got(value))
    x = float(value)
    if math.isnan(x):
        if allow_nan:
            return x
        refuse(repr(x) if isinstance(value, np.generic) else repr(value))
    if (math.isinf(x) and not allow_inf) or (
        minimum is not None and not (x > minimum if open_minimum else x >= minimum)
    ) or (maximum is not None and not (x < maximum if open_maximum else x <= maximum)):
        refuse(repr(x) if isinstance(value, np.generic) else repr(value))
    return x


def check_seed(seed, name="seed", *, generator=True, sklearn=False):
    """Return ``seed`` if it is a seed: the project's one rule for every ``seed`` argument.

    A seed is an integer >= 0 (a bool, float or str is refused, not read as one). Where a
    function draws from a generator (``generator=True``, for
    :func:`numpy.random.default_rng`), ``None`` (fresh entropy), a ``Generator``, a
    ``BitGenerator`` or a ``SeedSequence`` is taken as well; where the seed is recorded or
    spawns the children that make a parallel run equal to a serial one
    (``generator=False``), only the integer is. A scikit-learn ``random_state``
    (``sklearn=True``, implies ``generator=False``) must also be below :math:`2^{32}`, as
    :class:`numpy.random.RandomState` requires.

    Examples
    --------
    >>> check_seed(7)
    7
    >>> check_seed(2.5, generator=False)
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: seed must be an integer >= 0, got float 2.5
    >>> check_seed(-1)
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: seed must be an integer >= 0, None or a numpy.random \
Generator, BitGenerator or SeedSequence, got -1
    """
    generator = generator and not sklearn
    if generator and (seed is None or isinstance(seed, (np.random.Generator,
                                                        np.random.BitGenerator,
                                                        np.random.SeedSequence))):
        return seed
    rule = "an integer in [0, 2**32 - 1] (a scikit-learn random_state)" if sklearn else \
        "an integer >= 0" + (", None or a numpy.random Generator, BitGenerator or "
                             "SeedSequence" if generator else "")
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, numbers.Integral):
        got = f"{type(seed).__name__} {seed!r}" if isinstance(seed, numbers.Real) and not \
            isinstance(seed, (bool, np.bool_)) else _got(seed)
        raise ParameterError(f"{name} must be {rule}, got {got}")
    if seed < 0 or (sklearn and seed >= 2**32):
        raise ParameterError(f"{name} must be {rule}, got {int(seed)!r}")
    return int(seed)


def check_generator(rng, name="rng"):
    """Return ``rng`` if it is a :class:`numpy.random.Generator` (a seed is refused: a
    function that takes ``rng`` draws from the caller's stream, it does not start one).

    Examples
    --------
    >>> check_generator(0)
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: rng must be a numpy.random.Generator (e.g. \
numpy.random.default_rng(seed)), got 0
    """
    if not isinstance(rng, np.random.Generator):
        raise ParameterError(f"{name} must be a numpy.random.Generator (e.g. "
                             f"numpy.random.default_rng(seed)), got {_got(rng)}")  # fmt: skip
    return rng


def check_node(node, name="node"):
    """``node`` if it is a track node: ``time``, ``measurement`` (a row, -1 for a miss) and
    ``parent`` (a :class:`~topotrack.tracking.TrackNode`, or any node of that shape).

    Examples
    --------
    >>> try:
    ...     check_node(3.0)
    ... except ValueError as err:
    ...     print(str(err).split(", got ")[1])
    float 3.0 without time, measurement, parent
    """
    missing = [a for a in ("time", "measurement", "parent") if not hasattr(node, a)]
    if missing:
        raise ParameterError(f"{name} must be a track node (a TrackNode: time, measurement, "
                             f"parent), got {type(node).__name__} {node!r:.60} without "
                             f"{', '.join(missing)}")  # fmt: skip
    return node


def check_instance(value, name, types, what):
    """Return ``value`` if it is an instance of ``types``; ``what`` says what it must be
    (where such an object comes from), e.g. ``"a HeldOutSplits (from held_out_splits)"``.

    Examples
    --------
    >>> check_instance(None, "splits", tuple, "a tuple (from somewhere)")
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: splits must be a tuple (from somewhere), got NoneType None
    """
    if not isinstance(value, types):
        raise ParameterError(f"{name} must be {what}, got {_got(value)}")
    return value


def check_positive(value, name, *, allow_inf=False):
    """``check_real(value, name, minimum=0, open_minimum=True)``: a number > 0.

    Examples
    --------
    >>> check_positive(0.05, "birth_rate")
    0.05
    >>> check_positive(0, "birth_rate")
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: birth_rate must be a finite number > 0, got 0
    """
    return check_real(value, name, minimum=0.0, open_minimum=True, allow_inf=allow_inf)


def check_probability(value, name, *, open_low=False, open_high=False):
    """Return ``value`` as a ``float`` if it is a probability in [0, 1] (ends open if asked).

    Examples
    --------
    >>> check_probability(1, "weight")
    1.0
    >>> check_probability(0.9999, "gate_probability", open_low=True, open_high=True)
    0.9999
    >>> check_probability(1.5, "weight")
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: weight must be a finite number in [0, 1], got 1.5
    """
    return check_real(value, name, minimum=0.0, maximum=1.0, open_minimum=open_low,
                      open_maximum=open_high)  # fmt: skip


def check_bool(value, name):
    """Return ``value`` as a ``bool`` if it is ``True`` or ``False`` (NumPy's too).

    Strings (``"no"``), numbers and None are refused: a flag is never guessed.

    Examples
    --------
    >>> check_bool(np.True_, "negative_information")
    True
    >>> check_bool("no", "negative_information")
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: negative_information must be True or False, got str 'no'
    """
    if not isinstance(value, (bool, np.bool_)):
        raise ParameterError(f"{name} must be True or False, got {_got(value)}")
    return bool(value)


def _typed_array(value, name, kinds, what):
    """``np.asarray(value)`` if it is a rectangular array whose dtype kind is in ``kinds``.

    ``what`` names the entries in the error ("real numbers", "integers"); strings, ragged
    sequences and other dtypes (bool, object, str, complex) are refused, never cast.
    """
    if isinstance(value, (str, bytes)):
        raise ParameterError(f"{name} must hold {what}, got {_got(value)}")
    try:
        arr = np.asarray(value)
    except ValueError as err:  # ragged nested sequences
        raise ParameterError(f"{name} must be a rectangular array of {what}, got "
                             f"{_got(value)} ({err})") from err  # fmt: skip
    if arr.dtype.kind not in kinds:
        raise ParameterError(f"{name} must hold {what}, got an array of dtype {arr.dtype}")
    return arr


def check_array(value, name, *, ndim=None, shape=None, allow_nan=False, allow_inf=False,
                minimum=None, maximum=None, open_minimum=False, open_maximum=False,
                min_size=0):
    """Return ``value`` as a float64 array if it holds real numbers of the given shape.

    Parameters
    ----------
    value : array-like
        Real numbers: integer or float dtype. Object, string, bool and complex arrays are
        refused, not cast.
    name : str
    ndim : int, optional
        Required number of dimensions.
    shape : tuple, optional
        Required shape; ``None`` entries match any length (implies ``ndim``).
    allow_nan, allow_inf : bool, default=False
        Whether NaN or infinite entries belong.
    minimum, maximum, open_minimum, open_maximum
        A range every (non-NaN) entry must lie in.
    min_size : int, default=0
        Fewest entries.

    Examples
    --------
    >>> check_array([[1, 0], [0, 1]], "H", ndim=2)
    array([[1., 0.],
           [0., 1.]])
    >>> check_array([1.0, float("nan")], "mean", ndim=1)
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: mean must hold finite numbers, got nan at index 1
    >>> check_array(["1", "2"], "times")
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: times must hold real numbers, got an array of dtype <U1
    >>> check_array(np.zeros((2, 3)), "F", shape=(2, 2))
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: F must have shape (2, 2), got shape (2, 3)
    """
    arr = _typed_array(value, name, "iuf", "real numbers")
    arr = arr.astype(float, copy=False)
    if shape is not None:
        ndim = len(shape)
    if ndim is not None and arr.ndim != ndim:
        raise ParameterError(f"{name} must be {ndim}-D, got shape {arr.shape}")
    if shape is not None and any(s is not None and s != a for s, a in zip(shape, arr.shape,
                                                                          strict=True)):
        want = "(" + ", ".join("n" if s is None else str(s) for s in shape) + \
            ("," if len(shape) == 1 else "") + ")"
        raise ParameterError(f"{name} must have shape {want}, got shape {arr.shape}")
    if arr.size < min_size:
        raise ParameterError(
            f"{name} must hold at least {min_size} value{'s' * (min_size != 1)}, "
            f"got shape {arr.shape}"
        )
    finite = np.isfinite(arr)
    if not finite.all():
        bad = ~finite
        if allow_nan:
            bad &= ~np.isnan(arr)
        if allow_inf:
            bad &= ~np.isinf(arr)
        if bad.any():
            _refuse_entry(arr, bad, name, "finite numbers")
    if minimum is not None or maximum is not None:
        out = ~_in_range(arr, minimum, maximum, open_minimum, open_maximum) & ~np.isnan(arr)
        if out.any():
            rule = "values " + _bounds(minimum, maximum, open_minimum, open_maximum)
            _refuse_entry(arr, out, name, rule)
    return arr


def _refuse_entry(arr, bad, name, rule):
    index = tuple(int(i) for i in np.unravel_index(int(np.argmax(bad)), arr.shape))
    where = f" at index {index[0] if len(index) == 1 else index}" if arr.ndim else ""
    raise ParameterError(f"{name} must hold {rule}, got {float(arr[index])!r}{where}")


def check_increasing(value, name, *, min_size=1):
    """Return ``value`` as a 1-D float64 array of finite, strictly increasing numbers.

    Examples
    --------
    >>> check_increasing([0, 0.5, 1.0], "truth_times")
    array([0. , 0.5, 1. ])
    >>> check_increasing([0.0, 1.0, 1.0], "t")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: t must be strictly ..., got 1.0 after 1.0 at index 2
    """
    arr = check_array(value, name, ndim=1, min_size=min_size)
    steps = np.diff(arr)
    if np.any(steps <= 0):
        k = int(np.argmax(steps <= 0)) + 1
        raise ParameterError(
            f"{name} must be strictly increasing, got {float(arr[k])!r} after "
            f"{float(arr[k - 1])!r} at index {k}"
        )
    return arr


def check_spd(value, name, *, semidefinite=False, ndim=None, size=None, rtol=1e-10):
    """Return ``value`` as a float64 array of symmetric positive (semi)definite matrices.

    ``value`` is one ``(n, n)`` matrix or a stack ``(..., n, n)``. Symmetry is checked up
    to ``rtol`` times the largest entry; definiteness by the smallest eigenvalue, which must
    be ``> 0`` (``>= -rtol * max|entry|`` if ``semidefinite``: a covariance computed in
    floating point may be singular to round-off).

    Examples
    --------
    >>> check_spd([[2.0, 1.0], [1.0, 2.0]], "covariance")
    array([[2., 1.],
           [1., 2.]])
    >>> check_spd(-np.eye(2), "S", semidefinite=True)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: S must be ... semidefinite, got smallest eigenvalue -1.0
    >>> check_spd([[1.0, 2.0], [0.0, 1.0]], "P")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: P must be symmetric ..., got an asymmetry of 2.0
    """
    arr = check_array(value, name, ndim=ndim)
    rule = f"symmetric positive {'semi' if semidefinite else ''}definite"
    if arr.ndim < 2 or arr.shape[-1] != arr.shape[-2] or (size is not None
                                                          and arr.shape[-1] != size):
        n = "n" if size is None else size
        raise ParameterError(f"{name} must be ({n}, {n}) matrices, got shape {arr.shape}")
    if arr.size == 0:
        return arr
    scale = np.max(np.abs(arr), axis=(-2, -1))  # per matrix
    asym = np.max(np.abs(arr - np.swapaxes(arr, -1, -2)), axis=(-2, -1))
    if np.any(asym > rtol * scale):
        raise ParameterError(f"{name} must be {rule}, got an asymmetry of {float(np.max(asym))!r}")
    if arr.shape[-1] == 2:  # closed form, no LAPACK call per matrix
        a, b, c = arr[..., 0, 0], 0.5 * (arr[..., 0, 1] + arr[..., 1, 0]), arr[..., 1, 1]
        low = 0.5 * (a + c) - np.hypot(0.5 * (a - c), b)
    else:
        low = np.linalg.eigvalsh(arr)[..., 0]
    bad = (low < -rtol * scale) if semidefinite else (low <= 0.0)
    if np.any(bad):
        raise ParameterError(
            f"{name} must be {rule}, got smallest eigenvalue {float(np.min(low[bad]))!r}"
        )
    return arr


@functools.lru_cache(maxsize=16)
def _off_diagonal(n, lower):
    """Indices of the entries that must be zero in an (n, n) upper (lower) triangular matrix."""
    return np.triu_indices(n, 1) if lower else np.tril_indices(n, -1)


def check_triangular(value, name, *, lower=False, ndim=None, size=None):
    """Return ``value`` as a float64 array of triangular matrices with a nonzero diagonal.

    ``value`` is one ``(n, n)`` matrix or a stack ``(..., n, n)``, finite, exactly zero
    below (``lower``: above) the diagonal, no diagonal entry zero: the factors of a square
    root filter, whose log-determinant is read off the diagonal.

    Examples
    --------
    >>> check_triangular([[2.0, 1.0], [0.0, 3.0]], "R")
    array([[2., 1.],
           [0., 3.]])
    >>> check_triangular([[1.0, 0.5], [0.5, 1.0]], "L", lower=True)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: L must be lower ..., got 0.5 above the diagonal at (0, 1)
    """
    arr = check_array(value, name, ndim=ndim)
    rule = f"{'lower' if lower else 'upper'} triangular with a nonzero diagonal"
    if arr.ndim < 2 or arr.shape[-1] != arr.shape[-2] or (size is not None
                                                          and arr.shape[-1] != size):
        n = "n" if size is None else size
        raise ParameterError(f"{name} must be ({n}, {n}) matrices, got shape {arr.shape}")
    n = arr.shape[-1]
    rows, cols = _off_diagonal(n, lower)
    if arr[..., rows, cols].any():
        wrong = np.zeros(arr.shape, dtype=bool)
        wrong[..., rows, cols] = arr[..., rows, cols] != 0.0
        index = tuple(int(i) for i in np.unravel_index(int(np.argmax(wrong)), arr.shape))
        side = "above" if lower else "below"
        raise ParameterError(
            f"{name} must be {rule}, got {float(arr[index])!r} {side} the diagonal at {index[-2:]}"
        )
    diagonal = np.diagonal(arr, axis1=-2, axis2=-1)
    if np.any(diagonal == 0.0):
        k = int(np.argmax(diagonal == 0.0)) % n
        raise ParameterError(f"{name} must be {rule}, got a zero at diagonal entry {k}")
    return arr


def check_path(value, name="path", *, default=None):
    """Return ``value`` as a :class:`~pathlib.Path` if it is a non-empty str or path-like.

    The one rule of every file and folder argument. With ``default``, ``None`` stands for
    it (the argument's documented default folder); without, ``None`` is refused.

    Examples
    --------
    >>> check_path("table.csv")
    PosixPath('table.csv')
    >>> check_path(None, "figure_dir", default="figures")
    PosixPath('figures')
    >>> check_path(42)
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: path must be a file path (str or os.PathLike), got 42
    >>> check_path("")
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: path must be a non-empty file path, got str ''
    """
    if value is None and default is not None:
        value = default
    if not isinstance(value, (str, os.PathLike)):
        raise ParameterError(f"{name} must be a file path (str or os.PathLike), got {_got(value)}")
    if os.fspath(value) == "":
        raise ParameterError(f"{name} must be a non-empty file path, got {_got(value)}")
    return Path(value)


def check_records(value, name="records", *, min_size=0, keys=()):
    """Return ``value`` as a list if it is a sequence of dicts (at least ``min_size``).

    Every dict must hold each of ``keys`` (the fields the caller reads); the first record
    without one is named with what it lacks.

    Examples
    --------
    >>> check_records([{"seed": 0}], "rows", min_size=1)
    [{'seed': 0}]
    >>> check_records([], "rows", min_size=1)
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: rows must be a list of at least 1 dict, got list []
    >>> check_records(None)
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: records must be a list of dicts, got NoneType None
    >>> check_records([{"seed": 0, "correct": True}, {"seed": 1}], keys=("seed", "correct"))
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: records must be dicts with the keys ['correct', \
'seed'], got records[1] without 'correct' (it has ['seed'])
    """
    rule = "a list of dicts" if not min_size else (
        f"a list of at least {min_size} dict{'s' * (min_size != 1)}")
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__iter__") or \
            not hasattr(value, "__len__"):
        raise ParameterError(f"{name} must be {rule}, got {_got(value)}")
    out = list(value)
    if len(out) < min_size:
        raise ParameterError(f"{name} must be {rule}, got {_got(value)}")
    for i, r in enumerate(out):
        if not isinstance(r, dict):
            raise ParameterError(f"{name} must be {rule}, got {_got(r)} at index {i}")
        _check_keys(r, name, keys, f"{name}[{i}]", "dicts")
    return out


def _check_keys(record, name, keys, where, what):
    missing = [k for k in keys if k not in record]
    if missing:
        have = sorted(map(str, record))
        shown = have if len(have) <= 12 else [*have[:12], "..."]
        raise ParameterError(
            f"{name} must be {what} with the keys {sorted(map(str, keys))}, got {where} "
            f"without {', '.join(map(repr, missing))} (it has {shown})"
        )


def check_record(value, name, *, keys=()):
    """Return ``value`` if it is a dict (a mapping) holding each of ``keys``.

    Examples
    --------
    >>> check_record({"sup_norm": [0.1]}, "table", keys=("sup_norm", "bottleneck"))
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: table must be a dict with the keys ['bottleneck', \
'sup_norm'], got table without 'bottleneck' (it has ['sup_norm'])
    """
    if not isinstance(value, Mapping):
        raise ParameterError(f"{name} must be a dict with the keys {sorted(map(str, keys))}, "
                             f"got {_got(value)}")  # fmt: skip
    _check_keys(value, name, keys, name, "a dict")
    return value


_JSON_SCALARS = (str, int, float, bool, type(None))


def check_table(value, name="records", *, min_size=0):
    """Return ``value`` as a list of flat records: dicts whose every field is a scalar.

    A field holds a str, int, float, bool or None; a NumPy scalar is read as the Python
    number it holds (``np.int64(3)`` as ``3``: the same value, so a digest or a CSV cell
    does not depend on where a number was computed). An array, list or dict in a field is
    refused, with where it sits: a table cell holds one value.

    Examples
    --------
    >>> check_table([{"seed": np.int64(3), "rate": 0.5}])
    [{'seed': 3, 'rate': 0.5}]
    >>> check_table([{"seed": 0, "proba": np.zeros(2)}])
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: records must hold one scalar (str, number, bool or \
None) per field, got array([0., 0.]) at records[0]['proba']
    """
    out = []
    for i, r in enumerate(check_records(value, name, min_size=min_size)):
        row = {}
        for k, v in r.items():
            if isinstance(v, np.generic) and v.dtype.kind in "biufU":
                v = v.item()
            elif not isinstance(v, _JSON_SCALARS):
                raise ParameterError(f"{name} must hold one scalar (str, number, bool or None) "
                                     f"per field, got {_got(v)} at {name}[{i}][{k!r}]")  # fmt: skip
            row[k] = v
        out.append(row)
    return out




def check_json(value, name):
    """Return ``value`` if :func:`json.dumps` writes it as it is: dicts with str keys, lists,
    tuples, str, int, float, bool and None, nested (a NumPy array, integer or bool is
    refused, with where it sits, not converted; ``numpy.float64`` is a float).

    Examples
    --------
    >>> check_json({"seed": 0, "grid": [1.0, 2.0]}, "params")
    {'seed': 0, 'grid': [1.0, 2.0]}
    >>> check_json({"grid": np.arange(2)}, "params")
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: params must hold JSON data (dicts with str keys, \
lists, str, int, float, bool, None), got array([0, 1]) at params['grid']
    """
    rule = "JSON data (dicts with str keys, lists, str, int, float, bool, None)"
    stack = [(value, name)]
    while stack:
        item, where = stack.pop()
        if isinstance(item, dict):
            for k, v in item.items():
                if not isinstance(k, str):
                    raise ParameterError(f"{name} must hold {rule}, got the key {_got(k)} "
                                         f"in {where}")  # fmt: skip
                stack.append((v, f"{where}[{k!r}]"))
        elif isinstance(item, (list, tuple)):
            stack.extend((v, f"{where}[{i}]") for i, v in enumerate(item))
        elif not isinstance(item, _JSON_SCALARS):
            raise ParameterError(f"{name} must hold {rule}, got {_got(item)} at {where}")
    return value


def check_labels(value, name="y"):
    """Return ``value`` as an array of class labels: integers, bools, strings or finite floats.

    Object arrays (a label of any type) and NaN or infinite labels are refused.

    Examples
    --------
    >>> check_labels([0, 1, 1])
    array([0, 1, 1])
    >>> check_labels([0.0, float("inf")])
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: y must hold finite numbers, got inf at index 1
    """
    if isinstance(value, (str, bytes)):
        raise ParameterError(f"{name} must be an array of class labels, got {_got(value)}")
    arr = np.asarray(value)
    if arr.dtype.kind not in "biufU":
        raise ParameterError(f"{name} must hold class labels (numbers or strings), got an "
                             f"array of dtype {arr.dtype}")  # fmt: skip
    if arr.dtype.kind == "f":
        check_array(arr, name)
    return arr


def check_n_jobs(value, name="n_jobs"):
    """Return ``value`` if joblib may take it: None or a nonzero integer (-1: every core).

    Examples
    --------
    >>> check_n_jobs(-1)
    -1
    >>> check_n_jobs(2.5)
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: n_jobs must be a nonzero integer or None, got float 2.5
    """
    if value is None:
        return None
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise ParameterError(f"{name} must be a nonzero integer or None, got "
                             f"{type(value).__name__} {value!r}")  # fmt: skip
    if value == 0:
        raise ParameterError(f"{name} must be a nonzero integer or None, got 0")
    return int(value)


def check_integer_array(value, name, *, ndim=None, minimum=None):
    """Return ``value`` as an int64 array if it has an integer dtype (bools and floats refused).

    Examples
    --------
    >>> check_integer_array([[3, 4], [-1, 4]], "matches", ndim=2, minimum=-1)
    array([[ 3,  4],
           [-1,  4]])
    >>> check_integer_array([[3.0, 4.0]], "matches")
    Traceback (most recent call last):
    ...
    topotrack._validation.ParameterError: matches must hold integers, got an array of dtype float64
    """
    arr = _typed_array(value, name, "iu", "integers")
    if ndim is not None and arr.ndim != ndim:
        raise ParameterError(f"{name} must be {ndim}-D, got shape {arr.shape}")
    arr = arr.astype(np.int64, copy=False)
    if minimum is not None and arr.size and arr.min() < minimum:
        _refuse_entry(arr, arr < minimum, name, f"values >= {minimum:g}")
    return arr
