import numpy as np
import pytest

from topotrack._validation import ParameterError, check_integer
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
