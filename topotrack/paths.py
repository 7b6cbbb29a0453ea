"""Where the repository keeps its data, figures, notebooks and build products.

Paths come from the package, never from the working directory, so a notebook
or a test finds the same files wherever it is started.  The repository root is
the folder above the installed (editable) package; set ``TOPOTRACK_ROOT`` to
point elsewhere.
"""

import os
from pathlib import Path

from topotrack._validation import check_path

__all__ = [
    "ROOT",
    "DATA_DIR",
    "FIGURES_DIR",
    "NOTEBOOKS_DIR",
    "BUILD_DIR",
    "SCRATCH_FIGURES_DIR",
    "REPRODUCTION_REPORT",
    "output_dir",
]

ROOT = Path(os.environ.get("TOPOTRACK_ROOT", Path(__file__).resolve().parent.parent))
"""The repository's top folder."""

DATA_DIR = ROOT / "data"
"""SUMO inputs, shipped data sets and their checksum manifest."""

FIGURES_DIR = ROOT / "figures"
"""The committed figures, written by ``python -m topotrack reproduce``."""

NOTEBOOKS_DIR = ROOT / "notebooks"
"""The five parameterized notebooks and their paper-scale parameter files."""

BUILD_DIR = ROOT / "build"
"""Git-ignored products: executed notebooks, caches, figures of default runs."""

SCRATCH_FIGURES_DIR = BUILD_DIR / "figures"
"""Where notebooks save figures when no ``figure_dir`` is given (JupyterLab, nbval),
so that a run at small defaults never overwrites the committed figures."""

REPRODUCTION_REPORT = ROOT / "REPRODUCTION.md"
"""The reproduction report, written by ``python -m topotrack reproduce`` from the
notebooks' ``figures/claims_*.json``."""


def output_dir(directory=None):
    """The folder a notebook's products (figures, claims) go to.

    ``None`` means :data:`SCRATCH_FIGURES_DIR`, so that a run at a notebook's
    small defaults never overwrites the committed ``figures/``;
    ``python -m topotrack reproduce`` passes :data:`FIGURES_DIR` as the
    notebooks' ``figure_dir`` parameter.

    Examples
    --------
    >>> output_dir() == SCRATCH_FIGURES_DIR
    True
    >>> output_dir("figures").name
    'figures'
    """
    return check_path(directory, "directory", default=SCRATCH_FIGURES_DIR)
