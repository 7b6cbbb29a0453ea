"""The reproduce machinery on small stand-in notebooks, through the API and the command line."""

import json
import os

import nbformat
import pytest
import yaml

from topotrack import reproduce
from topotrack.__main__ import main


def _notebook(folder, name, body, figures, parameters):
    nb = nbformat.v4.new_notebook()
    params = nbformat.v4.new_code_cell("figure_dir = None\nscale = 1")
    params.metadata["tags"] = ["parameters"]
    nb.cells = [
        nbformat.v4.new_markdown_cell("# stand-in"),
        params,
        nbformat.v4.new_code_cell(body),
    ]
    nb.metadata["kernelspec"] = {
        "name": "python3",
        "display_name": "Python 3",
        "language": "python",
    }
    path = folder / f"{name}.ipynb"
    nbformat.write(nb, path)
    (folder / f"{name}.yaml").write_text(
        yaml.safe_dump({"parameters": parameters, "figures": figures})
    )
    return path


DRAW = """
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from topotrack.plotting import save_figure
fig, ax = plt.subplots()
_ = ax.plot(range(scale))
_ = save_figure(fig, "line", figure_dir)
print("scale", scale)
"""


@pytest.fixture
def folders(tmp_path):
    nbs, figs, build = tmp_path / "notebooks", tmp_path / "figures", tmp_path / "build"
    nbs.mkdir()
    return nbs, figs, build


def test_reproduce_runs_at_paper_scale_and_checks_figures(folders):
    nbs, figs, build = folders
    _notebook(nbs, "01_demo", DRAW, ["line"], {"scale": 7})
    records = reproduce.reproduce(
        ["01"],
        figure_dir=figs,
        build_dir=build,
        notebook_dir=nbs,
        progress_bar=False,
        echo=lambda s: None,
    )
    assert [r["name"] for r in records] == ["01_demo"]
    assert (figs / "line.png").stat().st_size > 0
    executed = nbformat.read(build / "01_demo.ipynb", as_version=4)
    text = json.dumps(executed.cells[-1].outputs)
    assert "scale 7" in text  # the YAML's paper-scale value reached the notebook


def test_missing_declared_figure_fails(folders):
    nbs, figs, build = folders
    _notebook(nbs, "02_demo", DRAW, ["line", "never_drawn"], {"scale": 2})
    with pytest.raises(reproduce.MissingFigures, match="never_drawn"):
        reproduce.reproduce(
            None,
            figure_dir=figs,
            build_dir=build,
            notebook_dir=nbs,
            progress_bar=False,
            echo=lambda s: None,
        )


def test_failing_cell_is_reported_with_its_error(folders):
    nbs, figs, build = folders
    _notebook(nbs, "03_broken", "raise ValueError('deliberate failure')", [], {})
    with pytest.raises(reproduce.NotebookFailed, match="ValueError: deliberate failure"):
        reproduce.reproduce(
            ["03_broken"],
            figure_dir=figs,
            build_dir=build,
            notebook_dir=nbs,
            progress_bar=False,
            echo=lambda s: None,
        )


def test_unknown_notebook_names_the_available_ones(folders):
    nbs, _, _ = folders
    _notebook(nbs, "01_demo", "pass", [], {})
    with pytest.raises(ValueError, match="no notebook named 'zz'; available: 01_demo"):
        reproduce.find_notebook("zz", nbs)


def test_cli_exit_code_and_message(folders, monkeypatch, capsys):
    nbs, figs, _ = folders
    _notebook(nbs, "01_broken", "1 / 0", [], {})
    monkeypatch.setattr(reproduce.paths, "NOTEBOOKS_DIR", nbs)
    assert main(["reproduce", "--no-progress", "--figure-dir", str(figs), "01"]) == 1
    assert "ZeroDivisionError" in capsys.readouterr().err
    assert main(["reproduce", "--list"]) == 0
    assert "01_broken" in capsys.readouterr().out


def test_strip_outputs_drops_images_and_stderr():
    nb = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell("x")
    cell.outputs = [
        nbformat.v4.new_output("stream", name="stdout", text="kept\n"),
        nbformat.v4.new_output("stream", name="stderr", text="progress\n"),
        nbformat.v4.new_output(
            "display_data", data={"image/png": "AAAA", "text/plain": "<Figure>"}
        ),
    ]
    cell.metadata["papermill"] = {"duration": 1.0}
    nb.cells = [cell]
    reproduce.strip_outputs(nb)
    assert [o.get("text") for o in nb.cells[0].outputs] == ["kept\n"]
    assert "papermill" not in nb.cells[0].metadata


def test_unknown_yaml_parameter_is_an_error(folders):
    nbs, figs, build = folders
    _notebook(nbs, "01_demo", DRAW, ["line"], {"scael": 3})
    with pytest.raises(ValueError, match=r"parameters \['scael'\] are not in the notebook"):
        reproduce.reproduce(
            None, figure_dir=figs, build_dir=build, notebook_dir=nbs, progress_bar=False, echo=print
        )


CLAIM = """
from topotrack.report import Claim, write_claims
_ = write_claims([Claim("demo.x", "Sec. I", "it works", f"scale {scale}", "holds")], "01",
                 figure_dir)
"""


def test_reproduce_writes_the_report_from_the_claims_of_the_run(folders):
    nbs, figs, build = folders
    _notebook(nbs, "01_demo", DRAW + CLAIM, ["line"], {"scale": 7})
    reproduce.reproduce(
        ["01"], figure_dir=figs, build_dir=build, notebook_dir=nbs, progress_bar=False,
        echo=lambda s: None,
    )  # fmt: skip
    text = (figs / "REPRODUCTION.md").read_text()  # not the repository's: figs is elsewhere
    assert text.startswith("# Reproduction report")
    assert "| Sec. I | it works | scale 7 | **holds** |  |" in text


def test_execute_stores_outputs_without_the_machine_paths(tmp_path):
    path = _notebook(
        tmp_path,
        "01_paths",
        "from topotrack import paths\nprint(paths.SCRATCH_FIGURES_DIR / 'a.png')\npaths.ROOT",
        [],
        {},
    )
    reproduce.refresh_outputs(str(path), progress_bar=False)
    nb = nbformat.read(path, as_version=4)
    stored = json.dumps([c.get("outputs", []) for c in nb.cells])
    assert "build/figures/a.png" in stored
    assert str(reproduce.paths.ROOT) not in stored


def test_a_claims_file_the_run_did_not_rewrite_is_an_error(folders):
    nbs, figs, build = folders
    _notebook(nbs, "01_demo", DRAW, ["line"], {"scale": 2})
    figs.mkdir()
    stale = figs / "claims_01.json"
    stale.write_text("{}")
    os.utime(stale, (1_000_000_000, 1_000_000_000))
    with pytest.raises(reproduce.MissingFigures, match="did not rewrite claims_01.json"):
        reproduce.reproduce(
            ["01"], figure_dir=figs, build_dir=build, notebook_dir=nbs, progress_bar=False,
            echo=lambda s: None,
        )  # fmt: skip


def test_a_hanging_cell_is_stopped_by_the_cell_timeout(folders):
    nbs, figs, build = folders
    _notebook(nbs, "04_hangs", "import time\nwhile True:\n    time.sleep(0.1)", [], {})
    with pytest.raises(reproduce.NotebookFailed, match=r"ran longer than cell_timeout = 3 s"):
        reproduce.reproduce(["04_hangs"], figure_dir=figs, build_dir=build, notebook_dir=nbs,
                            progress_bar=False, echo=lambda s: None, cell_timeout=3)


@pytest.mark.parametrize("timeout", [0, -1.0, float("nan"), "60"])
def test_a_bad_cell_timeout_is_refused(folders, timeout):
    nbs, figs, build = folders
    _notebook(nbs, "05_fast", "x = 1", [], {})
    with pytest.raises(ValueError, match="cell_timeout must be a finite number > 0"):
        reproduce.reproduce(["05_fast"], figure_dir=figs, build_dir=build, notebook_dir=nbs,
                            progress_bar=False, echo=lambda s: None, cell_timeout=timeout)


def test_cli_cell_timeout_is_passed_on_and_checked(folders, monkeypatch, capsys):
    nbs, figs, _ = folders
    _notebook(nbs, "06_hangs", "import time\ntime.sleep(60)", [], {})
    monkeypatch.setattr(reproduce.paths, "NOTEBOOKS_DIR", nbs)
    assert main(["reproduce", "--no-progress", "--figure-dir", str(figs), "--cell-timeout", "2",
                 "06"]) == 1
    assert "ran longer than cell_timeout = 2 s" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_:
        main(["reproduce", "--cell-timeout", "0", "06"])
    assert exit_.value.code == 2
    assert "--cell-timeout: must be a number in (0, 1e+07), got '0'" in capsys.readouterr().err
