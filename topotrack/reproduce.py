"""Run the notebooks headless through papermill: regenerate figures, refresh committed outputs.

Each notebook ``notebooks/NN_name.ipynb`` has beside it ``notebooks/NN_name.yaml`` with

``parameters``
    the paper-scale values papermill passes into the cell tagged ``parameters``
    (whose own defaults are small and fast: what JupyterLab users and nbval run);
``figures``
    the stems of the figures the notebook writes (``speeds`` for ``speeds.png``).

:func:`reproduce` runs notebooks at paper scale with kernel ``python3``, the
notebook folder as working directory, executed copies in the git-ignored
``build/notebooks/`` and figures in ``figures/``; it stops at the first failing
notebook with the failing cell's error and checks that every declared figure was
written by this run.  Then it renders the notebooks' claims files
(``figures/claims_*.json``) into the reproduction report ``REPRODUCTION.md``
(:mod:`topotrack.report`).  :func:`refresh_outputs` runs a notebook at its
defaults and stores it with its text outputs but without images, and without
the machine's absolute paths, for committing.

A committed notebook shows each figure it declares as a Markdown image of the paper-scale
``../figures/NAME.png`` under the cell that draws it (:func:`figure_markdown`), so a reader
sees the pictures on a code host or in JupyterLab before running anything;
:func:`shown_figures` reads them back and ``reproduce --list`` names any declared figure a
notebook does not show.  :func:`nan_in_outputs` finds ``nan`` printed where a number belongs.
"""

from __future__ import annotations

import dataclasses
import math
import re
import sys
import tempfile
import time
from pathlib import Path

import yaml

from topotrack import paths, report
from topotrack._validation import ParameterError, check_path, check_positive, check_records

__all__ = [
    "DEFAULT_CELL_TIMEOUT",
    "NotebookSpec",
    "NotebookFailed",
    "MissingFigures",
    "list_notebooks",
    "find_notebook",
    "reproduce",
    "run_notebook",
    "refresh_outputs",
    "strip_outputs",
    "relative_paths",
    "machine_prefixes",
    "figure_markdown",
    "shown_figures",
    "nan_in_outputs",
]

KERNEL = "python3"

DEFAULT_CELL_TIMEOUT = 4 * 3600
"""Seconds one cell may run before the notebook is stopped and reported (four hours).

Generous on purpose: the longest cell, notebook 05's paper-scale Monte Carlo sweep, takes
minutes from a warm cache and under an hour from a cold one on a laptop; a cell still running
after four hours is taken to hang. ``reproduce --cell-timeout`` changes it; ``None`` (in
Python) waits for ever.
"""


class NotebookFailed(RuntimeError):
    """A notebook raised in one of its cells."""


class MissingFigures(RuntimeError):
    """A notebook finished without writing every figure its YAML file declares."""


@dataclasses.dataclass(frozen=True)
class NotebookSpec:
    """A notebook and what its YAML file says about it."""

    path: Path
    parameters: dict
    figures: tuple

    @property
    def name(self):
        return self.path.stem

    @classmethod
    def from_path(cls, path):
        path = check_path(path)
        spec_file = path.with_suffix(".yaml")
        if not spec_file.exists():
            raise FileNotFoundError(
                f"{path.name} has no parameter file {spec_file.name} beside it "
                "(keys: parameters, figures)"
            )
        spec = yaml.safe_load(spec_file.read_text()) or {}
        unknown = set(spec) - {"parameters", "figures"}
        if unknown:
            raise ValueError(f"{spec_file.name}: unknown keys {sorted(unknown)}")
        parameters = spec.get("parameters") or {}
        figures = tuple(spec.get("figures") or ())
        if not isinstance(parameters, dict):
            raise ValueError(f"{spec_file.name}: parameters must be a mapping")
        return cls(path=path, parameters=parameters, figures=figures)


def list_notebooks(folder=None):
    """All notebooks of ``folder`` (default ``notebooks/``) with a YAML file, in name order.

    A ``folder`` that does not exist is refused (a misspelt one would otherwise look empty).
    """
    folder = check_path(folder, "folder", default=paths.NOTEBOOKS_DIR)
    if not folder.is_dir():
        raise ParameterError(f"folder must be an existing folder, got {str(folder)!r} "
                             f"({'a file' if folder.exists() else 'no such folder'})")
    return [
        NotebookSpec.from_path(p)
        for p in sorted(folder.glob("*.ipynb"))
        if p.with_suffix(".yaml").exists()
    ]


def find_notebook(name, folder=None):
    """The notebook named by a path, a stem (``01_persistence_tutorial``) or a prefix (``01``)."""
    candidate = check_path(name, "name")
    if candidate.suffix == ".ipynb" and candidate.exists():
        return NotebookSpec.from_path(candidate)
    available = list_notebooks(folder)
    stem = candidate.stem if candidate.suffix == ".ipynb" else str(name)
    matches = [s for s in available if s.name == stem] or [
        s for s in available if s.name.startswith(stem)
    ]
    if len(matches) != 1:
        names = ", ".join(s.name for s in available) or "none"
        what = "no notebook" if not matches else "several notebooks"
        raise ValueError(f"{what} named {name!r}; available: {names}")
    return matches[0]


def run_notebook(spec, output_path, *, parameters=None, progress_bar=True,
                 cell_timeout=DEFAULT_CELL_TIMEOUT):
    """Execute one notebook with papermill; raise :class:`NotebookFailed` on a cell error.

    A cell running longer than ``cell_timeout`` seconds (papermill's ``execution_timeout``;
    None: no limit) is interrupted and reported as :class:`NotebookFailed` as well, as is a
    kernel that dies.
    """
    import papermill
    from nbclient.exceptions import CellTimeoutError, DeadKernelError
    from papermill.exceptions import PapermillExecutionError

    if cell_timeout is not None:
        cell_timeout = check_positive(cell_timeout, "cell_timeout")

    if parameters:
        declared = papermill.inspect_notebook(str(spec.path))
        unknown = sorted(set(parameters) - set(declared))
        if unknown:
            raise ValueError(
                f"{spec.name}: parameters {unknown} are not in the notebook's parameters cell "
                f"(it declares {sorted(declared)})"
            )
    output_path = check_path(output_path, "output_path")
    output_path.parent.mkdir(parents=True, exist_ok=True)
    try:
        papermill.execute_notebook(
            str(spec.path),
            str(output_path),
            parameters=parameters or None,
            kernel_name=KERNEL,
            cwd=str(spec.path.parent),
            progress_bar=progress_bar,
            log_output=False,
            execution_timeout=None if cell_timeout is None else math.ceil(cell_timeout),
        )
    except CellTimeoutError as err:
        raise NotebookFailed(
            f"{spec.name}: a cell ran longer than cell_timeout = {cell_timeout:g} s and was "
            f"stopped (raise it with --cell-timeout if the cell is only slow)\n"
            f"--- executed copy: {output_path}"
        ) from err
    except DeadKernelError as err:
        raise NotebookFailed(f"{spec.name}: the kernel died ({err})\n"
                             f"--- executed copy: {output_path}") from err  # fmt: skip
    except PapermillExecutionError as err:
        source = err.source if len(err.source) < 2000 else err.source[:2000] + " ..."
        raise NotebookFailed(
            f"{spec.name}: cell {err.exec_count} raised {err.ename}: {err.evalue}\n"
            f"--- cell source ---\n{source}\n--- executed copy: {output_path}"
        ) from err


def reproduce(
    names=None, *, figure_dir=None, build_dir=None, notebook_dir=None, progress_bar=True,
    echo=print, cell_timeout=DEFAULT_CELL_TIMEOUT,
):
    """Run notebooks at paper scale and check their figures.

    Parameters
    ----------
    names : list of str, default=None
        Notebooks to run (paths, stems or prefixes such as ``"01"``); all by default.
    figure_dir : path, default=None
        Where figures go; default ``figures/``.
    build_dir : path, default=None
        Where executed copies go; default ``build/notebooks/``.
    notebook_dir : path, default=None
        Where the notebooks are; default ``notebooks/``.
    progress_bar : bool, default=True
        Show papermill's per-cell progress bar.
    echo : callable, default=print
        Receives one line per notebook.
    cell_timeout : float or None, default=DEFAULT_CELL_TIMEOUT
        Seconds one cell may run (:data:`DEFAULT_CELL_TIMEOUT`, four hours); a cell that
        runs longer stops the run with :class:`NotebookFailed`. None: no limit.

    Returns
    -------
    list of dict
        One record per notebook: ``name``, ``seconds``, ``figures`` (paths written).

    Notes
    -----
    A claims file ``claims_<NN>.json`` of a notebook run here must have been
    rewritten by that run (else :class:`MissingFigures`), so the report never
    shows an earlier run's numbers.  After the notebooks, the reproduction
    report is rewritten from every
    ``claims_*.json`` in ``figure_dir``: ``REPRODUCTION.md`` at the repository
    root when ``figure_dir`` is ``figures/``, else ``figure_dir/REPRODUCTION.md``
    (so a trial run elsewhere never overwrites the committed report).
    """
    figure_dir = check_path(figure_dir, "figure_dir", default=paths.FIGURES_DIR).resolve()
    build_dir = check_path(build_dir, "build_dir", default=paths.BUILD_DIR / "notebooks")
    if notebook_dir is not None:
        notebook_dir = check_path(notebook_dir, "notebook_dir")
    if names:
        specs = [find_notebook(n, notebook_dir) for n in names]
    else:
        specs = list_notebooks(notebook_dir)
    if not specs:
        folder = paths.NOTEBOOKS_DIR if notebook_dir is None else notebook_dir
        raise ValueError(f"no notebooks with a YAML parameter file in {folder}")
    records = []
    for k, spec in enumerate(specs, 1):
        echo(f"[{k}/{len(specs)}] {spec.name}: running at paper scale ...")
        start = time.time()
        params = dict(spec.parameters, figure_dir=str(figure_dir))
        run_notebook(spec, build_dir / spec.path.name, parameters=params,
                     progress_bar=progress_bar, cell_timeout=cell_timeout)
        written = _check_figures(spec, figure_dir, since=start)
        _check_claims_fresh(spec, figure_dir, since=start)
        seconds = time.time() - start
        echo(f"[{k}/{len(specs)}] {spec.name}: done in {seconds:.1f} s, {len(written)} figures")
        records.append({"name": spec.name, "seconds": seconds, "figures": written})
    if report.claims_files(figure_dir):
        default = figure_dir == Path(paths.FIGURES_DIR).resolve()
        target = paths.REPRODUCTION_REPORT if default else figure_dir / "REPRODUCTION.md"
        report.write_reproduction_report(figure_dir, target)
        echo(f"reproduction report: {target}")
    else:
        echo(f"no claims_*.json in {figure_dir}: reproduction report not written")
    return records


def _check_figures(spec, figure_dir, *, since):
    written, missing = [], []
    for stem in spec.figures:
        matches = [p for p in figure_dir.glob(f"{stem}.*") if p.stat().st_mtime >= since - 1]
        (written.extend(matches) if matches else missing.append(stem))
    if missing:
        raise MissingFigures(
            f"{spec.name} did not write these declared figures in this run: {', '.join(missing)} "
            f"(looked in {figure_dir})"
        )
    return sorted(written)


def _check_claims_fresh(spec, figure_dir, *, since):
    # A claims file the notebook did not rewrite would put an old run's numbers in the report.
    number = spec.name.split("_", 1)[0]
    stale = figure_dir / f"claims_{number}.json"
    if stale.exists() and stale.stat().st_mtime < since - 1:
        raise MissingFigures(
            f"{spec.name} did not rewrite {stale.name} in this run (it is from an earlier run): "
            "make the notebook write its claims with topotrack.report.write_claims, or delete "
            "the file"
        )


_IMAGE = re.compile(r"!\[[^\]]*\]\(\.\./figures/([\w.+-]+)\.png\)")


def figure_markdown(stem, alt, notebook):
    r"""The Markdown cell that shows ``figures/<stem>.png`` under the cell that draws it.

    ``alt`` says what the figure shows; the caption says it is the paper-scale run's figure
    and which command rewrites it (``notebook``: the notebook's number, ``"01"``).

    Examples
    --------
    >>> image, _, caption = figure_markdown("speeds", "two speed profiles", "01").split("\n")
    >>> image
    '![speeds: two speed profiles](../figures/speeds.png)'
    >>> caption[:60]
    '*`figures/speeds.png`: the paper-scale run (`python -m topot'
    """
    return (f"![{stem}: {alt}](../figures/{stem}.png)\n\n"
            f"*`figures/{stem}.png`: the paper-scale run (`python -m topotrack reproduce "
            f"{notebook}`). The cell above draws the same figure at this run's parameters.*")


def shown_figures(path):
    """``{stem: cell index}`` of the ``../figures/<stem>.png`` images a notebook's Markdown shows.

    Examples
    --------
    >>> import json, tempfile, pathlib
    >>> nb = {"cells": [{"cell_type": "markdown", "source": "![a](../figures/fig26.png)"}]}
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "n.ipynb"
    >>> _ = path.write_text(json.dumps(nb))
    >>> shown_figures(path)
    {'fig26': 0}
    """
    import json

    path = check_path(path)
    try:
        cells = json.loads(path.read_text())["cells"]
    except (json.JSONDecodeError, UnicodeDecodeError, KeyError, TypeError) as err:
        raise ParameterError(f"path must be a notebook (a .ipynb JSON file with cells), got "
                             f"{str(path)!r} ({type(err).__name__}: {err})") from err
    shown = {}
    for k, cell in enumerate(cells):
        if cell["cell_type"] == "markdown":
            text = "".join(cell["source"])
            for stem in _IMAGE.findall(text):
                shown.setdefault(stem, k)
    return shown


# "nan" as Python formats a float NaN (f-strings, str, repr); a pandas table prints a missing
# entry as "NaN", which a reader takes for what it is, an empty cell
_NAN_WORD = re.compile(r"(?<![\w.])nan(?![\w])")
_NAN_ANY = re.compile(r"(?<![\w.])nan(?![\w])", re.IGNORECASE)


def nan_in_outputs(outputs):
    r"""Snippets of cell outputs where ``nan`` stands where a number belongs.

    In a displayed Markdown output (the notebooks' claims tables and sentences) any ``nan``
    or ``NaN`` counts; in printed text, ``nan`` as Python formats a float NaN (``f"{x:.2f}"``)
    counts, while pandas' ``NaN`` (an empty entry of a printed table) does not.

    Examples
    --------
    >>> nan_in_outputs([{"output_type": "stream", "text": "the ratio is at least nan\n"}])
    ['the ratio is at least nan']
    >>> nan_in_outputs([{"output_type": "stream", "text": "window  NaN\n"}])
    []
    >>> nan_in_outputs([{"output_type": "display_data", "data": {"text/markdown": "| NaN |"}}])
    ['| NaN |']
    """
    outputs = check_records(outputs, "outputs")
    found = []

    def scan(text, pattern):
        text = "".join(text) if isinstance(text, list) else str(text)
        for m in pattern.finditer(text):
            start = text.rfind("\n", 0, m.start()) + 1
            end = text.find("\n", m.end())
            line = text[start:None if end < 0 else end].strip()
            found.append(line if len(line) <= 160 else
                         line[max(0, m.start() - start - 70): m.end() - start + 70])

    for out in outputs:
        if out.get("output_type") == "stream":
            scan(out.get("text", ""), _NAN_WORD)
        data = out.get("data", {})
        if "text/markdown" in data:
            scan(data["text/markdown"], _NAN_ANY)
        elif "text/plain" in data:
            scan(data["text/plain"], _NAN_WORD)
    return found


def machine_prefixes():
    """The absolute folders of this machine that :func:`strip_outputs` removes from outputs.

    The repository root (paths become relative to it: ``build/figures/speeds.png``),
    the Python environment (``<python>``), the temporary folder (``<tmp>``) and
    the home folder (``~``), longest first so the most specific one wins.
    """
    prefixes = {
        str(Path(paths.ROOT).resolve()): "",
        str(paths.ROOT): "",
        sys.prefix: "<python>/",
        sys.base_prefix: "<python>/",
        tempfile.gettempdir(): "<tmp>/",
        str(Path.home()): "~/",
    }
    return sorted(
        ((p.rstrip("/") + "/", r) for p, r in prefixes.items() if len(p.rstrip("/")) > 1),
        key=lambda item: -len(item[0]),
    )


def relative_paths(text, prefixes=None):
    """``text`` with the machine's absolute folders (:func:`machine_prefixes`) replaced.

    Examples
    --------
    >>> relative_paths("saved /srv/repo/build/figures/a.png", [("/srv/repo/", "")])
    'saved build/figures/a.png'
    >>> relative_paths("PosixPath('/srv/repo'), /srv/repos", [("/srv/repo/", "")])
    "PosixPath('.'), /srv/repos"
    """
    if not isinstance(text, str):
        raise ParameterError(f"text must be a str, got {type(text).__name__} {text!r}"[:200])
    if prefixes is not None:
        prefixes = list(prefixes) if not isinstance(prefixes, (str, bytes)) else [prefixes]
        if not all(isinstance(p, (tuple, list)) and len(p) == 2 and all(
                isinstance(x, str) for x in p) for p in prefixes):
            raise ParameterError(f"prefixes must be (prefix, replacement) pairs of str, got "
                                 f"{prefixes!r}"[:200])  # fmt: skip
    for prefix, replacement in machine_prefixes() if prefixes is None else prefixes:
        text = text.replace(prefix, replacement)
        # the folder itself, not followed by more of a name: /srv/repo -> "."
        bare = re.escape(prefix.rstrip("/")) + r"(?![\w.+-])"
        text = re.sub(bare, replacement.rstrip("/") or ".", text)
    return text


def _strip_paths(value, prefixes):
    if isinstance(value, str):
        return relative_paths(value, prefixes)
    if isinstance(value, list):
        return [_strip_paths(v, prefixes) for v in value]
    if isinstance(value, dict):
        return type(value)((k, _strip_paths(v, prefixes)) for k, v in value.items())
    return value


def strip_outputs(nb):
    """Drop images, stderr and execution metadata from an executed notebook (in place).

    Text outputs keep their content with the machine's absolute folders made
    relative (:func:`relative_paths`), so a committed notebook shows no path of
    the machine that ran it.
    """
    if not (hasattr(nb, "metadata") and hasattr(nb, "cells")):
        raise ParameterError(f"nb must be a notebook (nbformat.NotebookNode), got "
                             f"{type(nb).__name__}")  # fmt: skip
    prefixes = machine_prefixes()
    for key in ("papermill", "widgets"):
        nb.metadata.pop(key, None)
    for cell in nb.cells:
        cell.metadata.pop("papermill", None)
        cell.metadata.pop("execution", None)
        if cell.cell_type != "code":
            continue
        kept = []
        for out in cell.get("outputs", []):
            if out.get("output_type") == "stream" and out.get("name") == "stderr":
                continue
            data = out.get("data", {})
            if any(mime.startswith("image/") for mime in data):
                continue
            if "application/vnd.jupyter.widget-view+json" in data:
                continue
            for key in ("text", "data", "evalue", "traceback"):
                if key in out:
                    out[key] = _strip_paths(out[key], prefixes)
            kept.append(out)
        cell.outputs = kept
    return nb


def refresh_outputs(name, *, progress_bar=True):
    """Run a notebook at its defaults and store it in place with text outputs, no images."""
    import nbformat

    spec = find_notebook(name)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / spec.path.name
        run_notebook(spec, out, parameters=None, progress_bar=progress_bar)
        nb = nbformat.read(out, as_version=4)
    strip_outputs(nb)
    nbformat.write(nb, spec.path)
    return spec.path
