"""Argument checks shared by every module, so each rule is worded the same way everywhere."""

from __future__ import annotations

import numbers

__all__ = ["ParameterError", "check_integer"]


class ParameterError(ValueError, TypeError):
    """An argument of the wrong type or value.

    A subclass of both ``ValueError`` and ``TypeError`` (as scikit-learn's
    ``InvalidParameterError`` is), so callers may catch either.
    """


def check_integer(value, name, *, minimum):
    """Return ``value`` as an ``int`` if it is an integer (not a bool) ``>= minimum``.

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
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ParameterError(
            f"{name} must be an integer >= {minimum}, got {type(value).__name__} {value!r}"
        )
    if value < minimum:
        raise ParameterError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return int(value)
