"""Where SUMO lives and how to call it: binaries, ``SUMO_HOME``, the libsumo lock, scratch folders.

libsumo runs one simulation per process and is not thread-safe, so every run in
this package takes :data:`LIBSUMO_LOCK` for its whole duration; parallel work
uses processes (see :func:`topotrack.simulation.generate_behavior_dataset`).

SUMO reads its routes and networks from files, written to scratch folders
(:func:`scratch_folder`) named ``topotrack-<kind>-<pid>-<random>`` in the system's
temporary folder. They are removed on every exit path Python sees (the block ends, an
exception, interpreter exit); a process killed outright (a joblib or Dask worker
terminated with SIGKILL, a machine's OOM killer) leaves its folders behind, so each new
scratch folder first removes the folders of processes that no longer exist
(:func:`remove_stale_folders`).
"""

import atexit
import contextlib
import os
import re
import shutil
import subprocess
import tempfile
import threading
from pathlib import Path

__all__ = [
    "LIBSUMO_LOCK",
    "remove_stale_folders",
    "run_tool",
    "scratch_folder",
    "scratch_folder_for_process",
    "strip_header",
    "sumo_binary",
    "sumo_home",
    "sumo_version",
]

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


_SCRATCH = re.compile(r"^topotrack-[a-z]+-(\d+)-")


def _process_exists(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process
        return True
    return True


def remove_stale_folders(root=None):
    """Remove the scratch folders of processes that are gone; return how many.

    A folder ``topotrack-<kind>-<pid>-*`` in ``root`` (default the system's temporary
    folder) is stale when no process ``pid`` exists: its owner was killed before it could
    clean up. Folders of live processes are left alone, however old.
    """
    root = Path(tempfile.gettempdir() if root is None else root)
    removed = 0
    for folder in root.glob("topotrack-*-*-*"):
        match = _SCRATCH.match(folder.name)
        if match and folder.is_dir() and not _process_exists(int(match.group(1))):
            shutil.rmtree(folder, ignore_errors=True)
            removed += 1
    return removed


def _new_folder(kind, root):
    remove_stale_folders(root)
    return Path(tempfile.mkdtemp(prefix=f"topotrack-{kind}-{os.getpid()}-", dir=root))


@contextlib.contextmanager
def scratch_folder(kind, root=None):
    """A fresh scratch folder for one run, removed when the block ends (even on error).

    Examples
    --------
    >>> with scratch_folder("doc") as folder:
    ...     _ = (folder / "routes.xml").write_text("<routes/>")
    >>> folder.exists()
    False
    """
    folder = _new_folder(kind, root)
    try:
        yield folder
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def scratch_folder_for_process(kind, root=None):
    """A scratch folder that lives as long as this process (removed at interpreter exit)."""
    folder = _new_folder(kind, root)
    atexit.register(shutil.rmtree, folder, True)
    return folder
