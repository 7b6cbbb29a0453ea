"""Tests of topotrack.__main__: every command's --help, and the exit codes, through main(argv)."""

import subprocess
import sys

import pytest

from topotrack.__main__ import COMMANDS, build_parser, main

# an option that only the command's own module adds, per command
OWN_OPTION = {
    "reproduce": "--figure-dir",
    "execute": "notebooks",
    "data": "--regenerate",
    "behavior-model": "--regenerate",
    "montecarlo": "--backend",
}


def _exit_code(argv):
    with pytest.raises(SystemExit) as info:
        main(argv)
    return info.value.code


def test_top_level_help_lists_every_command(capsys):
    assert _exit_code(["--help"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("usage: python -m topotrack")
    words = " ".join(out.split())  # argparse wraps the help texts
    for name, help_text in COMMANDS.items():
        assert f"{name} {help_text}" in words
    assert set(OWN_OPTION) == set(COMMANDS)


@pytest.mark.parametrize("command", list(COMMANDS))
def test_every_command_has_help_with_its_own_options(command, capsys):
    assert _exit_code([command, "--help"]) == 0
    out = capsys.readouterr().out
    assert out.startswith(f"usage: python -m topotrack {command}")
    assert COMMANDS[command] in " ".join(out.split())  # the description
    assert OWN_OPTION[command] in out


def test_only_the_chosen_command_gets_its_options():
    parser, _ = build_parser("data")
    assert parser.parse_args(["data", "--jobs", "2"]).jobs == 2
    with pytest.raises(SystemExit):
        build_parser(None)[0].parse_args(["data", "--jobs", "2"])


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        ([], "the following arguments are required: COMMAND"),
        (["simulate"], "invalid choice: 'simulate'"),
        (["data", "--jobs", "two"], "argument --jobs: must be an integer >= 1, got 'two'"),
        (["data", "--variant", "tiny"], "argument --variant: invalid choice: 'tiny'"),
        (["execute"], "the following arguments are required: notebooks"),
        (["montecarlo", "--backend", "spark"], "argument --backend: invalid choice: 'spark'"),
    ],
)
def test_usage_errors_exit_with_2(argv, message, capsys):
    assert _exit_code(argv) == 2
    assert message in capsys.readouterr().err


def test_data_verifies_the_shipped_set(capsys):
    assert main(["data"]) == 0
    assert "behavior.npz: checksum OK" in capsys.readouterr().out


def test_behavior_model_verifies_the_shipped_models(capsys):
    assert main(["behavior-model"]) == 0
    out = capsys.readouterr().out
    assert "persistence_w10: held-out accuracy" in out and "summary_w20" in out


@pytest.mark.parametrize("command", ["data", "behavior-model"])
def test_verifying_an_empty_folder_fails_with_1(command, tmp_path, capsys):
    assert main([command, "--output", str(tmp_path)]) == 1
    assert capsys.readouterr().err.startswith(f"{command} failed: ")


def test_unknown_notebooks_fail_with_1(tmp_path, capsys):
    assert main(["execute", "no_such_notebook"]) == 1
    assert "execute failed: no notebook named 'no_such_notebook'" in capsys.readouterr().err
    assert main(["reproduce", "--no-progress", "--figure-dir", str(tmp_path), "99"]) == 1
    assert "reproduce failed: no notebook named '99'" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_python_dash_m_runs_main():
    done = subprocess.run([sys.executable, "-m", "topotrack", "reproduce", "--list"],
                          capture_output=True, text=True, check=False)  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert "05_monte_carlo: fig26" in done.stdout
    bad = subprocess.run([sys.executable, "-m", "topotrack"], capture_output=True, text=True,
                         check=False)  # fmt: skip
    assert bad.returncode == 2 and "required: COMMAND" in bad.stderr


@pytest.mark.parametrize("command", list(COMMANDS))
def test_every_option_has_help_and_shows_its_default(command, capsys):
    _, subparsers = build_parser(command)
    parser = subparsers[command]
    assert _exit_code([command, "--help"]) == 0
    words = " ".join(capsys.readouterr().out.split())
    for action in parser._actions:
        assert action.help, f"{command} {action.dest} has no help text"
        default = action.default
        if default is None or default is False or action.dest == "help":
            continue
        shown = " ".join(map(str, default)) if isinstance(default, list) else str(default)
        assert f"(default: {shown}" in words, (command, action.dest, shown)


def test_montecarlo_help_shows_the_paper_scale_defaults(capsys):
    assert _exit_code(["montecarlo", "--help"]) == 0
    words = " ".join(capsys.readouterr().out.split())
    for default in ("(default: 50 75 110 170 250 370 550 800)", "(default: 100)",
                    "(default: joblib)", "(default: 0)", "(default: -1)", "(default: 0.9)",
                    "(default: kinematic behavior)", "(default: build/montecarlo/)"):
        assert default in words


def test_top_level_help_speaks_to_users(capsys):
    assert _exit_code(["--help"]) == 0
    words = " ".join(capsys.readouterr().out.split())
    assert "Topological and Statistical Behavior Classifiers" in words
    assert "argparse" not in words
    assert "compiles the numba kernels" in words
