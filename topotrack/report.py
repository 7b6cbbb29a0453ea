"""The reproduction report: the paper's claims next to what the notebooks measure.

Each notebook ends by collecting :class:`Claim` records (the paper's words, our
number with its interval, a verdict) from the tables it has just computed, and
writes them with :func:`write_claims` as ``claims_<notebook>.json`` next to its
figures.  ``python -m topotrack reproduce`` then renders every
``figures/claims_*.json`` into ``REPRODUCTION.md`` at the repository root
(:func:`write_reproduction_report`), so the report is always what the code
computed in the last paper-scale run and never typed by hand.

A claims file is UTF-8 JSON with sorted keys and ``indent=1``, one object
``{"notebook": ..., "claims": [...]}`` with the claims in the order the
notebook gave them (the order a reader follows); the same claims give the same
bytes.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

from topotrack import paths
from topotrack._validation import check_path

__all__ = [
    "VERDICTS",
    "Claim",
    "write_claims",
    "read_claims",
    "claims_markdown",
    "claims_files",
    "reproduction_report",
    "write_reproduction_report",
]

VERDICTS = ("holds", "holds partly", "does not hold", "not testable")
"""The allowed verdicts of a :class:`Claim`."""

_REQUIRED = ("key", "section", "paper", "measured", "verdict")
_FIELDS = (*_REQUIRED, "note")


@dataclasses.dataclass(frozen=True)
class Claim:
    """One claim of the paper and what we measure for it.

    Parameters
    ----------
    key : str
        A stable identifier, e.g. ``"classifier.best_under_2pct"``.
    section : str
        Where in the paper, e.g. ``"Sec. V-C, fig:spd_err"``.
    paper : str
        The paper's words, quoted.
    measured : str
        Our number with its interval, as text.
    verdict : str
        Exactly one of :data:`VERDICTS`.
    note : str, default=""
        One line: why the verdict.

    Raises
    ------
    ValueError
        If a required field is empty, ``verdict`` is not one of :data:`VERDICTS`
        or ``note`` spans several lines; ``TypeError`` if a field is not a str.

    Examples
    --------
    >>> Claim("a.b", "Sec. I", "it works", "it does", "holds").verdict
    'holds'
    >>> Claim("a.b", "Sec. I", "it works", "it does", "true")
    Traceback (most recent call last):
    ...
    ValueError: Claim 'a.b': verdict must be one of 'holds', 'holds partly', 'does not hold', \
'not testable', got 'true'
    """

    key: str
    section: str
    paper: str
    measured: str
    verdict: str
    note: str = ""

    def __post_init__(self):
        _check_claim(self)


def _check_claim(claim):
    label = f"Claim {claim.key!r}" if isinstance(claim.key, str) and claim.key else "Claim"
    for name in _FIELDS:
        value = getattr(claim, name)
        if not isinstance(value, str):
            raise TypeError(f"{label}: {name} must be a str, got {type(value).__name__} {value!r}")
    for name in _REQUIRED:
        if not getattr(claim, name).strip():
            raise ValueError(
                f"{label}: {name} must be a non-empty string, got {getattr(claim, name)!r}"
            )
    if claim.verdict not in VERDICTS:
        allowed = ", ".join(repr(v) for v in VERDICTS)
        raise ValueError(f"{label}: verdict must be one of {allowed}, got {claim.verdict!r}")
    if "\n" in claim.note:
        raise ValueError(f"{label}: note must be one line, got {claim.note!r}")


def _check_notebook(notebook):
    if not isinstance(notebook, str) or not notebook.strip():
        raise ValueError(f"notebook must be a non-empty string such as '02', got {notebook!r}")
    if any(c in notebook for c in "/\\. ") or notebook != notebook.strip():
        raise ValueError(
            f"notebook must be a plain name such as '02' (no '/', '\\\\', '.' or spaces), "
            f"got {notebook!r}"
        )
    return notebook


def _check_claims(claims):
    if isinstance(claims, (str, bytes, Claim)) or not hasattr(claims, "__iter__"):
        raise TypeError(f"claims must be a sequence of Claim, got {type(claims).__name__}")
    claims = list(claims)
    if not claims:
        raise ValueError("claims must hold at least one Claim, got an empty sequence")
    seen = set()
    for k, claim in enumerate(claims):
        if not isinstance(claim, Claim):
            raise TypeError(f"claims[{k}] must be a Claim, got {type(claim).__name__} {claim!r}")
        _check_claim(claim)
        if claim.key in seen:
            raise ValueError(f"claims: key {claim.key!r} appears more than once")
        seen.add(claim.key)
    return claims


def _dumps(notebook, claims):
    payload = {"notebook": notebook, "claims": [dataclasses.asdict(c) for c in claims]}
    return json.dumps(payload, indent=1, sort_keys=True, ensure_ascii=False) + "\n"


def write_claims(claims, notebook: str, directory=None) -> Path:
    """Write ``claims`` as ``claims_<notebook>.json`` and return its path.

    Parameters
    ----------
    claims : sequence of Claim
        At least one; keys must be distinct.  Their order is kept.
    notebook : str
        The notebook's number, e.g. ``"02"``.
    directory : str or Path, default=None
        Target folder, resolved as the figures' (:func:`topotrack.paths.output_dir`):
        a notebook passes its ``figure_dir`` parameter, so ``None`` (the notebook's
        defaults) writes into the git-ignored ``build/figures/`` and
        ``python -m topotrack reproduce`` into ``figures/``.

    Returns
    -------
    pathlib.Path
        The file written; the same claims give the same bytes.

    Raises
    ------
    ValueError, TypeError
        If a claim is invalid, two claims share a key, or ``notebook`` is not a plain name.
    """
    notebook = _check_notebook(notebook)
    claims = _check_claims(claims)
    folder = paths.output_dir(directory)
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / f"claims_{notebook}.json"
    target.write_text(_dumps(notebook, claims), encoding="utf-8")
    return target


def _load(path):
    path = check_path(path)
    try:
        payload = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as err:
        raise ValueError(f"{path.name} is not valid JSON: {err}") from err
    if not isinstance(payload, dict) or set(payload) != {"notebook", "claims"}:
        raise ValueError(f"{path.name} must hold an object with keys 'claims' and 'notebook'")
    rows = payload["claims"]
    if not isinstance(rows, list):
        raise ValueError(f"{path.name}: 'claims' must be a list, got {type(rows).__name__}")
    claims = []
    for k, row in enumerate(rows):
        if not isinstance(row, dict) or not set(_REQUIRED) <= set(row) <= set(_FIELDS):
            raise ValueError(
                f"{path.name}: claims[{k}] must be an object with keys {list(_REQUIRED)} "
                f"and optionally 'note', got {row!r}"
            )
        claims.append(Claim(**row))
    return _check_notebook(payload["notebook"]), _check_claims(claims)


def read_claims(path) -> list[Claim]:
    """The claims of a file written by :func:`write_claims`, validated, in their order.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = write_claims([Claim("x.y", "Sec. II", "a", "b", "holds")], "07", tmp)
    ...     (path.name, read_claims(path)[0].key)
    ('claims_07.json', 'x.y')
    """
    return _load(path)[1]


def _cell(text):
    return " ".join(str(text).split()).replace("|", "\\|")


def claims_markdown(claims) -> str:
    """A markdown table of ``claims``: where, the paper's words, our number, verdict, why.

    Examples
    --------
    >>> print(claims_markdown([Claim("x.y", "Sec. II", "a | b", "0.5 [0.4, 0.6]", "holds")]))
    | where | the paper says | we measure | verdict | why |
    |---|---|---|---|---|
    | Sec. II | a \\| b | 0.5 [0.4, 0.6] | **holds** |  |
    """
    claims = _check_claims(claims)
    lines = ["| where | the paper says | we measure | verdict | why |", "|---|---|---|---|---|"]
    for c in claims:
        cells = [_cell(c.section), _cell(c.paper), _cell(c.measured), f"**{c.verdict}**"]
        lines.append("| " + " | ".join([*cells, _cell(c.note)]) + " |")
    return "\n".join(lines)


def claims_files(directory=None):
    """Every ``claims_*.json`` of ``directory`` (default ``figures/``), in name order."""
    folder = check_path(directory, "directory", default=paths.FIGURES_DIR)
    return sorted(folder.glob("claims_*.json"))


def _notebook_title(notebook):
    found = sorted(paths.NOTEBOOKS_DIR.glob(f"{notebook}_*.ipynb"))
    return f"`{found[0].stem}`" if len(found) == 1 else f"notebook {notebook}"


HEADER = """\
# Reproduction report

<!-- Written by `python -m topotrack reproduce` from figures/claims_*.json. Do not edit by hand:
     change the notebook that computes a claim and run the command again. -->

Written by `python -m topotrack reproduce` (`make figures`) from the claims files the notebooks
write at paper scale (`figures/claims_*.json`); **do not edit it by hand**. Each row is one claim
of Bendich et al., *Topological and Statistical Behavior Classifiers for Tracking Applications*:
the paper's words, the number our code measured in that run, and a verdict (holds, holds partly,
does not hold, not testable) with the reason. A test checks that this file is exactly what the
report writer makes from the committed claims files.
"""


def reproduction_report(directory=None) -> str:
    """The text of ``REPRODUCTION.md`` from every claims file of ``directory`` (``figures/``).

    One section per notebook, in notebook order, each a :func:`claims_markdown` table.

    Raises
    ------
    ValueError
        If ``directory`` holds no claims file, or a file is malformed or names
        another notebook than its file name says.
    """
    files = claims_files(directory)
    if not files:
        folder = check_path(directory, "directory", default=paths.FIGURES_DIR)
        raise ValueError(f"no claims_*.json files in {folder.name}/: run the notebooks first")
    parts = [HEADER]
    for path in files:
        notebook, claims = _load(path)
        if path.name != f"claims_{notebook}.json":
            raise ValueError(f"{path.name} holds the claims of notebook {notebook!r}")
        verdicts = [c.verdict for c in claims]
        tally = ", ".join(f"{verdicts.count(v)} {v}" for v in VERDICTS if v in verdicts)
        parts.append(
            f"## {_notebook_title(notebook)}\n\n"
            f"{len(claims)} claim{'' if len(claims) == 1 else 's'} ({tally}); "
            f"from `{path.name}`, written by "
            f"`python -m topotrack reproduce {notebook}`.\n\n{claims_markdown(claims)}\n"
        )
    return "\n".join(parts)


def write_reproduction_report(directory=None, target=None) -> Path:
    """Write :func:`reproduction_report` to ``target`` (default ``REPRODUCTION.md`` at the root)."""
    target = check_path(target, "target", default=paths.REPRODUCTION_REPORT)
    target.write_text(reproduction_report(directory), encoding="utf-8")
    return target
