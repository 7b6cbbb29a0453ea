"""Committed notebooks hold no absolute path of the machine that ran them."""

import re

import nbformat
import pytest

from topotrack import paths, reproduce

# A token that starts with "/" and has at least two folder levels (/work/x, /home/u/...),
# a Windows drive path, or a file URL; "m/s" or "1/300" do not match.
ABSOLUTE = re.compile(r"(?<![\w.~/<>-])/(?:[\w.+-]+/)+[\w.+-]*|\b[A-Za-z]:\\\\?[\w.-]+|file://")

NOTEBOOKS = sorted(paths.NOTEBOOKS_DIR.glob("*.ipynb"))


def _output_texts(nb):
    for k, cell in enumerate(nb.cells):
        for out in cell.get("outputs", []):
            parts = [out.get("text", ""), out.get("evalue", ""), *out.get("traceback", [])]
            parts += [v for v in out.get("data", {}).values() if isinstance(v, str)]
            for part in parts:
                yield k, "".join(part) if isinstance(part, list) else str(part)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_committed_outputs_hold_no_machine_path(path):
    nb = nbformat.read(path, as_version=4)
    found = [(k, m.group(0)) for k, text in _output_texts(nb) for m in ABSOLUTE.finditer(text)]
    assert not found, f"{path.name}: absolute paths in outputs (cell, path): {found[:5]}"


def test_pattern_catches_paths_and_spares_units():
    assert ABSOLUTE.search("[PosixPath('/work/main/build/figures/speeds.png')]")
    assert ABSOLUTE.search("saved to /home/user/x.png")
    assert ABSOLUTE.search(r"C:\Users\me")
    for fine in ("12 m/s", "1/300 of the paths", "build/figures/speeds.png", "<python>/lib/x"):
        assert not ABSOLUTE.search(fine), fine


def test_strip_outputs_makes_the_machine_paths_relative():
    root = str(paths.ROOT)
    nb = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell("x")
    cell.outputs = [
        nbformat.v4.new_output(
            "execute_result", {"text/plain": f"PosixPath('{root}/build/a.png')"}
        ),
        nbformat.v4.new_output("stream", name="stdout", text=f"wrote {root}/figures/b.png\n"),
    ]
    nb.cells = [cell]
    reproduce.strip_outputs(nb)
    texts = {t for _, t in _output_texts(nb) if t}
    assert texts == {"PosixPath('build/a.png')", "wrote figures/b.png\n"}


# --------------------------------------------------------------------------- what a reader sees


@pytest.mark.parametrize("spec", reproduce.list_notebooks(), ids=lambda s: s.name)
def test_every_declared_figure_is_shown_under_the_cell_that_draws_it(spec):
    nb = nbformat.read(spec.path, as_version=4)
    shown = reproduce.shown_figures(spec.path)
    assert sorted(shown) == sorted(spec.figures), f"{spec.name}: shows {sorted(shown)}"
    for stem, k in shown.items():
        assert (paths.FIGURES_DIR / f"{stem}.png").is_file(), stem
        above = next(c for c in reversed(nb.cells[:k]) if c.cell_type == "code")
        assert "save_figure(" in above.source, (stem, above.source[:200])
        assert "the paper-scale run" in nb.cells[k].source  # captioned as paper scale


def test_reproduce_list_names_a_declared_figure_a_notebook_does_not_show(tmp_path, capsys):
    from topotrack.__main__ import main

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("save_figure(fig, 'a')"),
                nbformat.v4.new_markdown_cell(reproduce.figure_markdown("a", "an a", "99"))]
    nbformat.write(nb, tmp_path / "99_x.ipynb")
    (tmp_path / "99_x.yaml").write_text("figures: [a, b]\n")
    assert main(["reproduce", "--list", str(tmp_path / "99_x.ipynb")]) == 0
    assert capsys.readouterr().out == "99_x: a, b (not shown in the notebook: b)\n"
    assert main(["reproduce", "--list"]) == 0
    assert "not shown" not in capsys.readouterr().out  # every committed notebook shows all


DOTTED = re.compile(r"\btopotrack(?:\.[A-Za-z_]\w*)+")


def _resolve(dotted):
    """The object a dotted ``topotrack.`` name names: the longest importable module, then its
    attributes."""
    import importlib

    parts = dotted.split(".")
    for n in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:n]))
        except ModuleNotFoundError:
            continue
        for attr in parts[n:]:
            obj = getattr(obj, attr)
        return obj
    raise ModuleNotFoundError(dotted)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_every_topotrack_name_in_a_notebook_resolves(path):
    nb = nbformat.read(path, as_version=4)
    names = {m.group(0).rstrip(".") for c in nb.cells for m in DOTTED.finditer(c.source)}
    assert names, path.name
    broken = []
    for name in sorted(names):
        try:
            _resolve(name)
        except (ImportError, AttributeError) as err:
            broken.append(f"{name}: {err}")
    assert not broken, broken


def test_the_name_check_catches_a_stale_module():
    with pytest.raises(AttributeError, match="no attribute 'behavior'"):
        _resolve("topotrack.tracking.behavior.BehaviorTerm")  # issue 25: renamed long ago
    assert _resolve("topotrack.tracking.behavior_term").__name__.endswith("behavior_term")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_committed_outputs_show_no_nan_where_a_number_belongs(path):
    nb = nbformat.read(path, as_version=4)
    found = [(k, text) for k, cell in enumerate(nb.cells)
             for text in reproduce.nan_in_outputs(cell.get("outputs", []))]
    assert not found, found


def test_nbval_run_fails_a_cell_that_prints_nan(tmp_path):
    # the hook of notebooks/conftest.py checks every cell's live output while nbval runs
    import shutil
    import subprocess
    import sys

    shutil.copy(paths.NOTEBOOKS_DIR / "conftest.py", tmp_path / "conftest.py")
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell('print(f"ratio at least {float(\'nan\'):.2f}")'),
                nbformat.v4.new_code_cell('print("window  NaN")')]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nbformat.write(nb, tmp_path / "t.ipynb")
    done = subprocess.run([sys.executable, "-m", "pytest", "--nbval-lax", "--nbval-current-env",
                           "-p", "no:cacheprovider", "-q", str(tmp_path / "t.ipynb"),
                           "--rootdir", str(tmp_path), "-c", "/dev/null"],
                          capture_output=True, text=True, cwd=tmp_path, check=False)
    assert "1 failed, 1 passed" in done.stdout, done.stdout[-2000:]
    assert "nan where a number belongs" in done.stdout
