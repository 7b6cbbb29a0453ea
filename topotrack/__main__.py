"""The command line: ``python -m topotrack COMMAND`` (all of the package's argparse code).

``reproduce [NOTEBOOK ...]``
    run the notebooks headless at paper scale, regenerate ``figures/`` and ``REPRODUCTION.md``;
``execute NOTEBOOK ...``
    run notebooks at their small defaults and store their text outputs (for committing);
``data [--variant shipped|overlap] [--regenerate] [--jobs N]``
    verify, or regenerate through SUMO, a behavior data set;
``behavior-model [--regenerate]``
    verify, or refit, the tracker's shipped behavior classifiers;
``montecarlo [--levels ...] [--backend joblib|serial|dask]``
    the fig26 sweep: association success against angular noise.

Each command's options are checked here (types and ranges): a bad invocation prints the
command's usage and one line naming the bad argument, and exits with status 2; an error of the
library while running prints one line and exits with status 1. Every option's help shows its
default. The work is done by library functions, imported by name in each command.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

from topotrack import __version__

DESCRIPTION = (
    "Regenerate the figures and the reproduction report of Bendich et al., \"Topological "
    "and Statistical Behavior Classifiers for Tracking Applications\", check the shipped "
    "data, and run the Monte Carlo study of the tracker."
)
"""What ``python -m topotrack --help`` says the program does."""

EPILOG = (
    "Run 'python -m topotrack COMMAND --help' for a command's options and their defaults. "
    "A bad invocation prints the usage and one error line (exit status 2); a failure while "
    "running prints one line (exit status 1). The first run after installing compiles the "
    "numba kernels (about half a minute); later runs read them from numba's cache."
)

COMMANDS = {  # command -> what it does (its help line)
    "reproduce": "run the notebooks at paper scale and regenerate every figure",
    "execute": "run notebooks at their defaults and store their text outputs in place",
    "data": "verify or regenerate the SUMO data sets in data/",
    "behavior-model": "verify or refit the behavior classifiers the tracker loads from data/",
    "montecarlo": "run the fig26 Monte Carlo sweep (serial, joblib or Dask)",
}


# --------------------------------------------------------------------------- help


class _HelpFormatter(argparse.HelpFormatter):
    """argparse's help, with ``(default: ...)`` after every option that has a default.

    Options without a default (None) or flags (False) show none; a help text that words
    its own default (``default`` in it) is left alone; a list default is written the way
    it is typed (``50 75 110``).
    """

    def _get_help_string(self, action):
        text = action.help or ""
        default = action.default
        if (default is None or default is False or default == argparse.SUPPRESS
                or "default" in text
                or not action.option_strings and action.nargs not in ("?", "*")):
            return text
        shown = " ".join(str(v) for v in default) if isinstance(default, list) else default
        return f"{text} (default: {str(shown).replace('%', '%%')})"


# --------------------------------------------------------------------------- argument types


def _integer(minimum):
    def parse(text):
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"must be an integer >= {minimum}, got {text!r}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"must be an integer >= {minimum}, got {value}")
        return value

    return parse


def _jobs(text):
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value == 0 or value < -1:
        raise argparse.ArgumentTypeError(
            f"must be a positive integer or -1 (all cores), got {text!r}")
    return value


def _number(low, high, *, closed_low=False, closed_high=False):
    def parse(text):
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        ok = math.isfinite(value) and (value >= low if closed_low else value > low) and (
            value <= high if closed_high else value < high)
        if not ok:
            left, right = "[" if closed_low else "(", "]" if closed_high else ")"
            raise argparse.ArgumentTypeError(f"must be a number in {left}{low:g}, {high:g}{right}, "
                                             f"got {text!r}")
        return value

    return parse


# --------------------------------------------------------------------------- reproduce, execute


def _reproduce_options(p):
    p.add_argument("notebooks", nargs="*",
                   help="notebooks to run (path, stem or prefix such as 01); all by default")
    p.add_argument("--list", action="store_true",
                   help="list the notebooks and their figures (and any figure a notebook does "
                        "not show under the cell that draws it)")
    p.add_argument("--figure-dir", type=Path, default=None,
                   help="where figures and claims go (default: figures/); REPRODUCTION.md is "
                        "written at the repository root for figures/, else into this folder")
    p.add_argument("--no-progress", action="store_true", help="no per-cell progress bar")
    p.add_argument("--cell-timeout", type=_number(0.0, 1e7), default=None, metavar="SECONDS",
                   help="stop a notebook whose cell runs longer than this (default "
                        "topotrack.reproduce.DEFAULT_CELL_TIMEOUT, four hours)")


def _reproduce(args):
    from topotrack import reproduce

    if args.list:
        specs = reproduce.list_notebooks()
        if args.notebooks:
            specs = [reproduce.find_notebook(name) for name in args.notebooks]
        for spec in specs:
            shown = reproduce.shown_figures(spec.path)
            hidden = [f for f in spec.figures if f not in shown]
            note = f" (not shown in the notebook: {', '.join(hidden)})" if hidden else ""
            print(f"{spec.name}: {', '.join(spec.figures) or '(no figures)'}{note}")
        return 0
    timeout = reproduce.DEFAULT_CELL_TIMEOUT if args.cell_timeout is None else args.cell_timeout
    reproduce.reproduce(args.notebooks, figure_dir=args.figure_dir,
                        progress_bar=not args.no_progress, cell_timeout=timeout)
    return 0


def _execute_options(p):
    p.add_argument("notebooks", nargs="+", help="notebooks to refresh (path, stem or prefix)")


def _execute(args):
    from topotrack import reproduce

    for name in args.notebooks:
        print(f"refreshed {reproduce.refresh_outputs(name)}")
    return 0


# --------------------------------------------------------------------------- data


def _data_options(p):
    from topotrack.datasets import VARIANTS
    from topotrack.simulation.run import DEFAULT_SEED

    p.add_argument("--variant", choices=sorted(VARIANTS), default="shipped",
                   help="which behavior data set: the shipped one, or 'overlap', whose driver "
                        "classes overlap in every parameter")
    p.add_argument("--regenerate", action="store_true",
                   help="rebuild the data set through SUMO and rewrite the manifest")
    p.add_argument("--jobs", type=_integer(1), default=1, metavar="N",
                   help="worker processes for --regenerate (the result does not depend on it)")
    p.add_argument("--n-paths", type=_integer(2), default=None,
                   help="vehicles (default 1000; with --regenerate only)")
    p.add_argument("--n-samples", type=_integer(2), default=None,
                   help="samples per path (default 360; with --regenerate only)")
    p.add_argument("--seed", type=_integer(0), default=None,
                   help=f"generator seed (default {DEFAULT_SEED}, the shipped set's; with "
                        "--regenerate only)")
    p.add_argument("--output", type=Path, default=None,
                   help="folder to write / verify (default: the repository's data/)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def _data_summary(data, out):
    import numpy as np

    from topotrack import datasets

    n = len(data.target)
    acc = datasets.max_speed_threshold_accuracy(data.positions, data.times, data.target)
    print(f"paths: {n} ({int(np.sum(data.target))} aggressive), samples: {len(data.times)}, "
          f"complete: {int(np.sum(data.complete))}", file=out)
    print(f"teleports: {int(np.sum(data.teleports))}, vehicles in collisions: "
          f"{int(np.count_nonzero(data.collisions))}, vehicles braking harder than their decel: "
          f"{int(np.count_nonzero(data.emergency_brakes))} "
          f"({int(np.sum(data.emergency_brakes))} steps)", file=out)
    print(f"max-speed threshold accuracy (best in-sample): {acc:.3f}", file=out)
    if "variant" in data.params:
        sep = datasets.driver_param_separability(data)
        print("best single-threshold error of each driver parameter (in-sample): "
              + ", ".join(f"{k} {v:.3f}" for k, v in sep.items()), file=out)


def _data(args, parser):
    import numpy as np

    from topotrack import datasets
    from topotrack.simulation.run import DEFAULT_SEED, generate_behavior_dataset

    if not args.regenerate:
        given = [f"--{k.replace('_', '-')}" for k in ("n_paths", "n_samples", "seed")
                 if getattr(args, k) is not None]
        if given:
            parser.error(f"{', '.join(given)} only apply with --regenerate")
        data = datasets.load_behavior_dataset(args.output, variant=args.variant)
        print(f"{datasets.data_folder(args.output) / datasets.VARIANTS[args.variant]['file']}: "
              "checksum OK")
        _data_summary(data, sys.stdout)
        return 0
    start = time.perf_counter()
    data = generate_behavior_dataset(
        args.n_paths or 1000, args.n_samples or 360,
        DEFAULT_SEED if args.seed is None else args.seed, n_jobs=args.jobs,
        progress=not args.no_progress, variant=args.variant,
    )
    elapsed = time.perf_counter() - start
    if int(np.sum(data.teleports)) + int(np.count_nonzero(~data.complete)):
        print(f"error: {int(np.sum(data.teleports))} teleports and "
              f"{int(np.count_nonzero(~data.complete))} early exits; not written", file=sys.stderr)
        _data_summary(data, sys.stderr)
        return 1
    manifest = datasets.write_behavior_dataset(data, args.output)
    spec = datasets.VARIANTS[args.variant]
    entry = (manifest["files"][datasets.BEHAVIOR_FILE] if spec["section"] is None
             else manifest[spec["section"]])
    print(f"generated in {elapsed:.1f} s with {args.jobs} job(s); wrote "
          f"{datasets.data_folder(args.output)} ({spec['file']}: {entry['bytes'] / 1e6:.2f} MB, "
          f"sha256 {entry['sha256'][:16]}...)")
    _data_summary(data, sys.stdout)
    return 0


# --------------------------------------------------------------------------- behavior-model


def _model_options(p):
    from topotrack.experiments.behavior_training import DEFAULT_TRAINING

    p.add_argument("--regenerate", action="store_true",
                   help="refit the behavior models and rewrite their manifest section")
    p.add_argument("--output", type=Path, default=None,
                   help="folder to write / verify (default: the repository's data/)")
    p.add_argument("--seed", type=_integer(0), default=DEFAULT_TRAINING["seed"],
                   help=f"training seed (default: {DEFAULT_TRAINING['seed']}, the shipped "
                        "models')")


def _model(args, parser):
    from topotrack import datasets
    from topotrack.experiments import behavior_training

    if args.regenerate:
        models = behavior_training.regenerate_behavior_models(args.output, progress=True,
                                                              seed=args.seed)
    else:
        if args.output is not None and not args.output.is_dir():
            raise FileNotFoundError(f"--output folder {args.output} not found")
        models = datasets.load_behavior_models(args.output)
    for key, m in sorted(models.models.items()):
        print(f"{key}: held-out accuracy {m.metrics['held_out_accuracy']:.3f}, log-loss "
              f"{m.metrics['held_out_log_loss_raw']:.3f} -> "
              f"{m.metrics['held_out_log_loss_tempered']:.3f} at temperature "
              f"{m.temperature:.3f}")
    return 0


# --------------------------------------------------------------------------- montecarlo


def _montecarlo_options(p):
    from topotrack.experiments.association_study import PAPER_LEVELS
    from topotrack.experiments.sweep import BACKENDS, DEFAULT_CACHE_DIR
    from topotrack.paths import ROOT

    p.add_argument("--levels", type=_number(0.0, 1e5), nargs="+", metavar="MICRORADIANS",
                   default=[round(x * 1e6) for x in PAPER_LEVELS],
                   help="angular noise levels, microradians (the paper-scale 8)")
    p.add_argument("--trials", type=_integer(1), default=100, metavar="N",
                   help="trials per level (the paper: 100)")
    p.add_argument("--trackers", nargs="+", default=["kinematic", "behavior"], metavar="NAME",
                   help="tracker variants: kinematic, behavior[-summary|-samples][-w<seconds>]")
    p.add_argument("--seed", type=_integer(0), default=0,
                   help="root of the trial seeds (every level uses the same trials)")
    p.add_argument("--backend", choices=BACKENDS, default="joblib",
                   help="where the trials run: this process, local worker processes "
                        "(joblib) or a Dask cluster; the table is the same")
    p.add_argument("--jobs", type=_jobs, default=-1, metavar="N",
                   help="workers (-1: all cores)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="Dask scheduler address such as tcp://host:8786 (implies --backend "
                        "dask)")
    p.add_argument("--local-cluster", action="store_true",
                   help="run on a new Dask LocalCluster (implies --backend dask)")
    p.add_argument("--threshold", type=_number(0.0, 1.0, closed_high=True), default=0.9,
                   metavar="RATE", help="success rate whose crossing is printed, in (0, 1]")
    p.add_argument("--csv", default=None, metavar="PATH",
                   help="write the table there as CSV (no wall-clock times: a rerun writes "
                        "the same bytes), and the trials' run times beside it as "
                        "<name>.timings.csv")
    p.add_argument("--cache-dir", default=None, metavar="FOLDER",
                   help="where each trial's result is cached, so an interrupted sweep "
                        f"resumes (default: {DEFAULT_CACHE_DIR.relative_to(ROOT)}/)")
    p.add_argument("--no-cache", action="store_true",
                   help="compute every trial again; read and write no cache")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def _urad(x):
    if math.isinf(x):
        return "below the grid" if x < 0 else "beyond the grid"
    return f"{1e6 * x:.0f} urad"


def _montecarlo(args, parser):
    from topotrack.experiments.association_study import noise_sweep
    from topotrack.experiments.scenario import parse_tracker
    from topotrack.experiments.statistics import (
        paired_comparison,
        summarize_trials,
        threshold_crossing,
    )

    for name in args.trackers:
        try:
            parse_tracker(name)
        except ValueError as err:
            parser.error(f"argument --trackers: {err}")
    backend = "dask" if (args.scheduler or args.local_cluster) else args.backend
    # x / 1e6 is the float nearest to x microradians (x * 1e-6 is not: 100 -> 9.99...e-05)
    levels = [x / 1e6 for x in args.levels]
    timings = None if args.csv is None else Path(args.csv).with_suffix(".timings.csv")
    start = time.perf_counter()
    table = noise_sweep(
        levels, n_trials=args.trials, trackers=args.trackers, seed=args.seed, backend=backend,
        n_jobs=args.jobs, scheduler=args.scheduler, use_cache=not args.no_cache,
        cache_dir=args.cache_dir, progress=not args.no_progress, csv_path=args.csv,
        timings_path=timings,
    )
    print(f"{len(levels)} levels x {args.trials} trials x {len(args.trackers)} trackers "
          f"({backend}) in {time.perf_counter() - start:.1f} s")
    if args.csv is not None:
        print(f"table: {args.csv}; run times: {timings}")
    for r in summarize_trials(table):
        print(f"sigma {1e6 * r['sigma_angle']:6.0f} urad  {r['tracker']:>18}: "
              f"{r['n_correct']:4d}/{r['n_trials']:<4d} = {r['success_rate']:.3f} "
              f"[{r['success_low']:.3f}, {r['success_high']:.3f}]")
    if {"kinematic", "behavior"} <= set(args.trackers):
        for r in paired_comparison(table):
            print(f"sigma {1e6 * r['sigma_angle']:6.0f} urad  behavior - kinematic: "
                  f"{r['difference']:+.3f} [{r['difference_low']:+.3f}, "
                  f"{r['difference_high']:+.3f}], discordant {r['baseline_only']}/"
                  f"{r['treatment_only']}, McNemar p = {r['mcnemar_p']:.3g}")
    if len(set(levels)) >= 2:
        for r in threshold_crossing(table, threshold=args.threshold, seed=args.seed):
            low, point, high = (_urad(r[k]) for k in ("crossing_low", "crossing", "crossing_high"))
            print(f"{r['tracker']:>18} falls below {args.threshold:.0%} at {point} [{low}, {high}]")
    else:
        print("one level: no crossing")
    return 0


# --------------------------------------------------------------------------- the parser

_COMMANDS = {  # name -> (add options, run)
    "reproduce": (_reproduce_options, lambda args, parser: _reproduce(args)),
    "execute": (_execute_options, lambda args, parser: _execute(args)),
    "data": (_data_options, _data),
    "behavior-model": (_model_options, _model),
    "montecarlo": (_montecarlo_options, _montecarlo),
}


def build_parser(command=None):
    """The argument parser; only ``command``'s options are built (they import its modules)."""
    parser = argparse.ArgumentParser(prog="python -m topotrack", description=DESCRIPTION,
                                     epilog=EPILOG, formatter_class=_HelpFormatter)
    parser.add_argument("--version", action="version", version=f"topotrack {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    subparsers = {}
    for name, (add, _) in _COMMANDS.items():
        subparsers[name] = p = sub.add_parser(name, help=COMMANDS[name], description=COMMANDS[name],
                                              formatter_class=_HelpFormatter)
        if name == command:
            add(p)
    return parser, subparsers


def main(argv=None):
    """Run one command; returns its exit status (0 done, 1 failed, 2 bad invocation)."""
    argv = sys.argv[1:] if argv is None else list(argv)
    command = argv[0] if argv and argv[0] in _COMMANDS else None
    parser, subparsers = build_parser(command)
    args = parser.parse_args(argv)
    _, run = _COMMANDS[args.command]
    try:
        return run(args, subparsers[args.command])
    except (ValueError, TypeError, FileNotFoundError, OSError, RuntimeError) as err:
        print(f"{args.command} failed: {err}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
