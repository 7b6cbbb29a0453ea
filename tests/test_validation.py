import numpy as np
import pytest

from topotrack._validation import (
    ParameterError,
    check_array,
    check_bool,
    check_increasing,
    check_integer,
    check_positive,
    check_probability,
    check_real,
    check_spd,
    check_triangular,
)
from topotrack.tracking.murty import k_best_assignments


@pytest.mark.parametrize("value", [1, 5, np.int64(3)])
def test_accepts_integers(value):
    assert check_integer(value, "n", minimum=1) == int(value)
    assert type(check_integer(value, "n", minimum=1)) is int


@pytest.mark.parametrize(
    ("value", "match"),
    [
        (0, r"^n must be an integer >= 1, got 0$"),
        (2.5, r"^n must be an integer >= 1, got float 2.5$"),
        (True, r"^n must be an integer >= 1, got bool True$"),
        ("3", r"^n must be an integer >= 1, got str '3'$"),
    ],
)
def test_rejects_with_one_wording(value, match):
    with pytest.raises(ParameterError, match=match):
        check_integer(value, "n", minimum=1)


def test_parameter_error_is_both_value_and_type_error():
    assert issubclass(ParameterError, ValueError) and issubclass(ParameterError, TypeError)


def test_a_fractional_k_is_no_longer_truncated():
    # k_best_assignments used int(k), which turned 2.5 into 2 silently.
    with pytest.raises(ValueError, match="k must be an integer >= 1, got float 2.5"):
        k_best_assignments(np.zeros((2, 2)), 2.5)


# ----------------------------------------------------------------- the other checks

@pytest.mark.parametrize(
    ("value", "match"),
    [
        (True, r"^x must be a finite number > 0, got bool True$"),
        ("3", r"^x must be a finite number > 0, got str '3'$"),
        (float("nan"), r"^x must be a finite number > 0, got nan$"),
        (float("inf"), r"^x must be a finite number > 0, got inf$"),
        (0.0, r"^x must be a finite number > 0, got 0.0$"),
        (None, r"^x must be a finite number > 0, got NoneType None$"),
    ],
)
def test_positive_refuses(value, match):
    with pytest.raises(ParameterError, match=match):
        check_positive(value, "x")


def test_real_accepts_numpy_scalars_and_returns_float():
    assert type(check_real(np.float32(0.5), "x")) is float
    assert check_real(np.int64(2), "x", minimum=2) == 2.0
    assert check_real(float("inf"), "x", minimum=0.0, allow_inf=True) == float("inf")
    with pytest.raises(ParameterError, match=r"got -inf"):
        check_real(float("-inf"), "x", minimum=0.0, allow_inf=True)


@pytest.mark.parametrize("value", [-0.1, 1.0000001, float("nan")])
def test_probability_refuses_outside_the_unit_interval(value):
    with pytest.raises(ParameterError, match=r"^p must be a finite number in \[0, 1\]"):
        check_probability(value, "p")


def test_open_probability_refuses_its_ends():
    with pytest.raises(ParameterError, match=r"in \(0, 1\), got 1"):
        check_probability(1, "p", open_low=True, open_high=True)


@pytest.mark.parametrize("value", ["no", 0, 1, None, "False"])
def test_bool_refuses_non_bools(value):
    with pytest.raises(ParameterError, match=r"^flag must be True or False, got "):
        check_bool(value, "flag")


@pytest.mark.parametrize(
    ("value", "match"),
    [
        (np.array(["1.0"]), r"dtype <U3"),
        (np.array([1.0], dtype=object), r"dtype object"),
        (np.array([True, False]), r"dtype bool"),
        (np.array([1j]), r"dtype complex128"),
        ([[1.0], [1.0, 2.0]], r"rectangular"),
        ([1.0, float("inf")], r"finite numbers, got inf at index 1"),
    ],
)
def test_array_refuses_without_coercing(value, match):
    with pytest.raises(ParameterError, match=match):
        check_array(value, "a")


def test_array_shape_range_and_allowed_nan():
    with pytest.raises(ParameterError, match=r"^a must have shape \(n, 2\), got shape \(3, 3\)$"):
        check_array(np.zeros((3, 3)), "a", shape=(None, 2))
    with pytest.raises(ParameterError, match=r"values in \[0, 1\], got 2.0 at index \(1, 0\)"):
        check_array([[0.5], [2.0]], "a", minimum=0.0, maximum=1.0)
    out = check_array([1.0, np.nan], "a", allow_nan=True)
    assert out.dtype == np.float64 and np.isnan(out[1])


def test_increasing_refuses_reversed_duplicated_and_nan_times():
    for times in ([1.0, 0.0], [0.0, 0.0], [0.0, np.nan]):
        with pytest.raises(ParameterError, match=r"^t must "):
            check_increasing(times, "t")


def test_spd_checks_symmetry_and_eigenvalues():
    stack = np.stack([np.eye(2), 2 * np.eye(2)])
    assert check_spd(stack, "P").shape == (2, 2, 2)
    with pytest.raises(ParameterError, match=r"smallest eigenvalue 0.0"):
        check_spd(np.diag([1.0, 0.0]), "P")
    assert check_spd(np.diag([1.0, 0.0]), "P", semidefinite=True)[1, 1] == 0.0
    with pytest.raises(ParameterError, match=r"must be \(n, n\) matrices, got shape \(2, 3\)"):
        check_spd(np.zeros((2, 3)), "P")


def test_triangular_checks_the_zero_side_and_the_diagonal():
    R = np.array([[1.0, 2.0], [0.0, 3.0]])
    assert check_triangular(R, "R") is not None
    with pytest.raises(ParameterError, match=r"got 2.0 above the diagonal at \(0, 1\)"):
        check_triangular(R, "L", lower=True)
    with pytest.raises(ParameterError, match=r"got a zero at diagonal entry 1"):
        check_triangular(np.diag([1.0, 0.0]), "R")
    with pytest.raises(ParameterError, match=r"finite numbers, got nan"):
        check_triangular(np.diag([1.0, np.nan]), "R")
