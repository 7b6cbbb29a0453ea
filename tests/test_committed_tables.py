"""The committed tables equal what the code computes now: a fixed sample of trial records.

``figures/fig26.csv`` (and the two sweep tables beside it) are written by notebook 05 through
``python -m topotrack reproduce 05``. A change that moves a trial's outcome without regenerating
them would leave figures that no longer belong to the code; these tests recompute a fixed sample
of rows (the same trials every run: no tuning on them) and compare every deterministic field:
counts, verdicts and labels exactly, real numbers to 1e-9 relative (BLAS kernels differ between
CPUs, e.g. AVX2 and AVX-512 ones, in the last bits of a sum: measured 4e-13 relative on
``p_right`` between two machines, same packages).
"""

import csv
import math

import pytest

from topotrack import paths
from topotrack.experiments.association_study import detection_trial
from topotrack.experiments.intersection_trial import run_intersection_trial
from topotrack.experiments.sweep import NONDETERMINISTIC

# table -> trial indices, recomputed at every level (grid point) of that table
SAMPLE = {"fig26.csv": (0, 53), "mc_clutter.csv": (3,), "mc_detection.csv": (5,)}


def _rows(name):
    with (paths.FIGURES_DIR / name).open(newline="") as f:
        return list(csv.DictReader(f))


def _as_written(value):
    return repr(value) if isinstance(value, float) else str(value)


def _same(written, value):
    if isinstance(value, float):
        return math.isclose(float(written), value, rel_tol=1e-9, abs_tol=1e-12)
    return written == str(value)


def _cases():
    for name, trials in SAMPLE.items():
        rows = _rows(name)
        for point in sorted({int(r["point"]) for r in rows}):
            for k in trials:
                group = [r for r in rows if int(r["point"]) == point and int(r["trial"]) == k]
                if group:
                    yield pytest.param(name, group, id=f"{name}-point{point}-trial{k}")


def _recompute(name, group):
    first = group[0]
    kwargs = {"trackers": tuple(r["tracker"] for r in group),
              "sigma_angle": float(first["sigma_angle"])}
    if name == "mc_detection.csv":
        return detection_trial(int(first["seed"]), v_ref=float(first["v_ref"]), **kwargs)
    if name == "mc_clutter.csv":
        kwargs["clutter_rate"] = float(first["clutter_rate"])
    return run_intersection_trial(int(first["seed"]), **kwargs)


@pytest.mark.parametrize(("name", "group"), list(_cases()))
def test_committed_trial_records_equal_the_code(name, group):
    records = _recompute(name, group)
    assert len(records) == len(group)
    for written, record in zip(group, records, strict=True):
        for key, value in record.items():
            if key in NONDETERMINISTIC:
                continue
            if isinstance(value, float) and math.isnan(value):
                assert written[key] == "nan", key
            else:
                assert _same(written[key], value), (key, written[key], _as_written(value))


@pytest.mark.parametrize("name", list(SAMPLE))
def test_committed_tables_hold_no_wall_clock_column(name):
    # a faithful rerun (`make figures` on a fresh clone) must leave `git status` clean: the run
    # times go to build/timings/, not into a committed table
    with (paths.FIGURES_DIR / name).open(newline="") as f:
        header = next(csv.reader(f))
    assert not set(header) & set(NONDETERMINISTIC), header
    assert {"point", "trial", "seed", "tracker", "correct", "p_right"} <= set(header)
