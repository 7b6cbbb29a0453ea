"""Where SUMO lives and how to call it: binaries, ``SUMO_HOME``, the libsumo lock.

libsumo runs one simulation per process and is not thread-safe, so every run in
this package takes :data:`LIBSUMO_LOCK` for its whole duration; parallel work
uses processes (see :func:`topotrack.simulation.generate_behavior_dataset`).
"""

import os
import re
import subprocess
import threading
from pathlib import Path

__all__ = ["LIBSUMO_LOCK", "sumo_home", "sumo_binary", "sumo_version", "run_tool", "strip_header"]

LIBSUMO_LOCK = threading.RLock()
"""Held while a libsumo simulation is running in this process."""


def sumo_home() -> Path:
    """The SUMO installation of the ``eclipse-sumo`` wheel; also sets ``SUMO_HOME``.

    Raises
    ------
    ImportError
        If the ``eclipse-sumo`` package is not installed.
    """
    try:
        import sumo
    except ImportError as err:  # pragma: no cover - environment problem
        raise ImportError(
            "the SUMO simulator is needed here: pip install eclipse-sumo libsumo "
            "(pinned in environment.txt)"
        ) from err
    home = Path(sumo.SUMO_HOME)
    os.environ["SUMO_HOME"] = str(home)
    return home


def sumo_binary(name: str) -> str:
    """Path of one SUMO executable (``sumo``, ``netgenerate``, ``netconvert``...)."""
    path = sumo_home() / "bin" / name
    if not path.exists():
        raise FileNotFoundError(f"SUMO tool {name!r} not found at {path}")
    return str(path)


def sumo_version() -> str:
    """SUMO's version string, e.g. ``'1.28.0'``, as the ``sumo`` binary reports it."""
    out = subprocess.run(
        [sumo_binary("sumo"), "--version"], capture_output=True, text=True, check=True
    ).stdout
    match = re.search(r"\b(\d+\.\d+\.\d+\S*)", out)
    return match.group(1) if match else out.splitlines()[0]


def run_tool(name: str, args: list[str]) -> None:
    """Run a SUMO command-line tool, raising ``RuntimeError`` with its output on failure."""
    cmd = [sumo_binary(name), *args]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(
            f"{name} failed (exit {proc.returncode}): {' '.join(cmd)}\n{proc.stdout}{proc.stderr}"
        )


_HEADER = re.compile(r"<!-- generated on .*?-->\s*", re.DOTALL)


def strip_header(path: Path) -> None:
    """Remove SUMO's ``<!-- generated on DATE ... -->`` comment so the file is reproducible.

    The comment holds the wall-clock time and the absolute output path, the only
    parts of a SUMO network file that differ between two identical builds.
    """
    path = Path(path)
    text = path.read_text(encoding="utf-8")
    path.write_text(_HEADER.sub("", text, count=1), encoding="utf-8")
