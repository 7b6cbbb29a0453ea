"""What nbval's run of the notebooks (``make notebooks``) checks beyond the marked outputs.

nbval executes every cell at the notebook's defaults; after each cell, its live outputs must
not show ``nan`` where a number belongs (:func:`topotrack.reproduce.nan_in_outputs`): a
sentence or a claims table that prints ``nan`` fails the cell, whether or not the cell is
marked ``# NBVAL_CHECK_OUTPUT``.
"""

import pytest

from topotrack.reproduce import nan_in_outputs


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_call(item):
    outcome = yield
    outputs = getattr(item, "test_outputs", None)
    if outcome.excinfo is None and outputs:
        found = nan_in_outputs(outputs)
        if found:
            outcome.force_exception(AssertionError(
                f"{item.name}: nan where a number belongs in the displayed output: {found[:3]}"))
