"""Load, verify and regenerate the data sets shipped in ``data/``.

``data/`` holds the SUMO inputs (the city grid ``city.net.xml``, its
configuration ``behavior.sumocfg``, the tracker's ``intersection.net.xml``),
the behavior data set ``behavior.npz`` and ``manifest.json``: every file's
SHA-256 and size, the generator's parameters (the default seed among them) and
SUMO's version. The ``.npz`` is written reproducibly (fixed zip timestamps,
sorted entries), so regenerating with the same parameters gives the same bytes.

A second variant of the behavior data set, ``behavior_overlap.npz``
(:data:`VARIANTS`), is made by the same recipe with the driver laws of
:data:`topotrack.simulation.drivers.OVERLAP_DRIVER_CLASSES`, in which no
single SUMO parameter gives the class away; it keeps its own manifest section
(``"overlap"``: the same keys as the shipped set's, with ``file`` and
``sha256``), so regenerating one variant never changes the other's bytes or
section.

Command line (wired as ``python -m topotrack data``)::

    python -m topotrack data                  # verify and summarize the shipped set
    python -m topotrack data --regenerate     # rebuild it through SUMO, rewrite the manifest
    python -m topotrack data --regenerate --jobs 2 --n-paths 20 --output /tmp/small
    python -m topotrack data --variant overlap [--regenerate --jobs 2]
"""

import hashlib
import io
import json
import zipfile

import numpy as np

from topotrack._validation import (
    ParameterError,
    check_array,
    check_bool,
    check_increasing,
    check_json,
    check_labels,
    check_path,
    check_record,
)

__all__ = [
    "BEHAVIOR_FILE",
    "BEHAVIOR_MODEL_FILE",
    "BEHAVIOR_MODEL_KEY",
    "MANIFEST_FILE",
    "REGENERATE_COMMAND",
    "VARIANTS",
    "ChecksumError",
    "data_folder",
    "file_sha256",
    "best_threshold_error",
    "driver_param_separability",
    "load_behavior_dataset",
    "load_behavior_models",
    "write_behavior_dataset",
    "max_speed_threshold_accuracy",
    "read_manifest_section",
    "update_manifest_section",
    "verify_manifest_file",
    "write_npz",
]

BEHAVIOR_FILE = "behavior.npz"
MANIFEST_FILE = "manifest.json"
BEHAVIOR_MODEL_FILE = "behavior_model.npz"
"""The tracker's fitted behavior classifiers (:class:`~topotrack.behavior_model.BehaviorModels`)."""
BEHAVIOR_MODEL_KEY = "behavior_model"
"""Their section of ``manifest.json``."""
REGENERATE_COMMAND = "python -m topotrack data --regenerate"
"""The command that rebuilds ``data/`` (quoted in every checksum error)."""

VARIANTS = {
    "shipped": {"file": BEHAVIOR_FILE, "section": None, "command": REGENERATE_COMMAND},
    "overlap": {
        "file": "behavior_overlap.npz",
        "section": "overlap",
        "command": "python -m topotrack data --variant overlap --regenerate",
    },
}
"""The behavior data set's variants: file, manifest section (``None``: the top level), command."""

_ARRAYS = (
    "positions", "times", "target", "target_names", "driver_params", "depart_times",
    "collisions", "teleports", "emergency_brakes", "complete", "sumo_seeds",
)  # fmt: skip
_ZIP_DATE = (1980, 1, 1, 0, 0, 0)
_DATASET_KEYS = ("command", "default_seed", "description", "events", "files", "generator",
                 "sumo_version")  # fmt: skip


class ChecksumError(ValueError):
    """A data file does not match the SHA-256 recorded in the manifest."""


def data_folder(data_dir=None):
    """The folder of the shipped data: ``data_dir``, or the repository's ``data/`` if None."""
    from .paths import DATA_DIR

    return check_path(data_dir, "data_dir", default=DATA_DIR)


def file_sha256(path):
    """The SHA-256 (hex) of a file's bytes."""
    return hashlib.sha256(check_path(path).read_bytes()).hexdigest()


def _write_npz(path, arrays):
    """``np.savez_compressed`` with fixed timestamps and order: same arrays, same bytes."""
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for name in sorted(arrays):
            buf = io.BytesIO()
            np.lib.format.write_array(buf, np.ascontiguousarray(arrays[name]), allow_pickle=False)
            info = zipfile.ZipInfo(f"{name}.npy", date_time=_ZIP_DATE)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            zf.writestr(info, buf.getvalue(), compresslevel=9)


def write_npz(path, arrays):
    """Write ``arrays`` (name -> array, no objects) to ``path``: same arrays, same bytes.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> with tempfile.TemporaryDirectory() as d:
    ...     write_npz(Path(d) / "a.npz", {"x": np.arange(3)})
    ...     a = file_sha256(Path(d) / "a.npz")
    ...     write_npz(Path(d) / "b.npz", {"x": np.arange(3)})
    ...     a == file_sha256(Path(d) / "b.npz")
    True
    """
    path = check_path(path)
    if not isinstance(arrays, dict) or not arrays:
        raise ParameterError(f"arrays must be a non-empty dict of name -> array, got "
                             f"{type(arrays).__name__}")  # fmt: skip
    for name, value in arrays.items():
        if not isinstance(name, str) or not name:
            raise ParameterError(f"arrays must be keyed by non-empty str names, got {name!r}")
        if np.asarray(value).dtype.kind not in "biufcUS":
            raise ParameterError(f"arrays[{name!r}] must hold numbers, bools or strings (no "
                                 f"objects: the file is read without pickle), got dtype "
                                 f"{np.asarray(value).dtype}")  # fmt: skip
    _write_npz(path, arrays)


def _read_manifest(folder):
    path = folder / MANIFEST_FILE
    if not path.exists():
        return {}
    return json.loads(path.read_text(encoding="utf-8"))


def _write_manifest(folder, manifest):
    (folder / MANIFEST_FILE).write_text(
        json.dumps(manifest, indent=2, sort_keys=True) + "\n", encoding="utf-8"
    )


def _check_key(key):
    if not isinstance(key, str) or not key:
        raise ParameterError(f"key must be a non-empty str, got {type(key).__name__} {key!r}")
    return key


def update_manifest_section(key, section, data_dir=None):
    """Set the top-level ``key`` of ``<data_dir>/manifest.json`` to ``section`` (a JSON dict).

    For files other than the behavior data set (e.g. the fitted behavior
    models of :mod:`topotrack.experiments.behavior_training`), which keep their own
    section; :func:`write_behavior_dataset` keeps such sections.
    Returns the whole manifest.
    """
    key = _check_key(key)
    if key in _DATASET_KEYS:
        raise ValueError(f"key must not be one of the data set's own keys {_DATASET_KEYS}, "
                         f"got {key!r}")  # fmt: skip
    section = check_json(section, "section")
    folder = data_folder(data_dir)
    folder.mkdir(parents=True, exist_ok=True)
    manifest = _read_manifest(folder)
    manifest[key] = section
    _write_manifest(folder, manifest)
    return manifest


def read_manifest_section(key, data_dir=None):
    """The top-level ``key`` of the manifest; ``FileNotFoundError`` if it is absent."""
    key = _check_key(key)
    folder = data_folder(data_dir)
    manifest = _read_manifest(folder)
    if key not in manifest:
        raise FileNotFoundError(
            f"{folder / MANIFEST_FILE} has no {key!r} section (keys: {sorted(manifest)})"
        )
    return manifest[key]


def verify_manifest_file(key, data_dir=None):
    """Check the file of manifest section ``key`` (its ``file``, ``sha256``) against its SHA-256.

    Returns the file's path and bytes. Raises ``FileNotFoundError`` if the
    section or file is missing and :class:`ChecksumError` if it does not
    match, both naming the section's ``command`` that regenerates it.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> with tempfile.TemporaryDirectory() as d:
    ...     _ = (Path(d) / "m.bin").write_bytes(b"abc")
    ...     _ = update_manifest_section("model", {"file": "m.bin", "sha256": file_sha256(
    ...         Path(d) / "m.bin"), "command": "make it"}, d)
    ...     path, raw = verify_manifest_file("model", d)
    ...     _ = (Path(d) / "m.bin").write_bytes(b"abd")
    ...     verify_manifest_file("model", d)
    Traceback (most recent call last):
    ...
    topotrack.datasets.ChecksumError: ...m.bin has SHA-256 ..., but the manifest section ...
    """
    folder = data_folder(data_dir)
    section = read_manifest_section(key, folder)
    command = section.get("command", "its regeneration command")
    path = folder / section["file"]
    if not path.exists():
        raise FileNotFoundError(f"{path} not found; regenerate it with `{command}`")
    raw = path.read_bytes()
    got = hashlib.sha256(raw).hexdigest()
    if got != section.get("sha256"):
        raise ChecksumError(
            f"{path} has SHA-256 {got}, but the manifest section {key!r} records "
            f"{section.get('sha256')}; regenerate it with `{command}`"
        )
    return path, raw


def _regen_hint(data_dir, variant="shipped"):
    where = "" if data_dir is None else f" --output {data_dir}"
    return f"regenerate it with `{VARIANTS[variant]['command']}{where}`"


def _variant(variant):
    if variant not in VARIANTS:
        raise ValueError(f"variant must be one of {sorted(VARIANTS)}, got {variant!r}")
    return VARIANTS[variant]


def _events(data):
    return {
        "collision_steps": int(np.sum(data["collisions"])),
        "vehicles_in_collisions": int(np.count_nonzero(data["collisions"])),
        "teleports": int(np.sum(data["teleports"])),
        "emergency_brake_steps": int(np.sum(data["emergency_brakes"])),
        "vehicles_emergency_braking": int(np.count_nonzero(data["emergency_brakes"])),
        "early_exits": int(np.count_nonzero(~data["complete"])),
    }


def _check_dataset(data):
    """``data`` if it holds every array and parameter :func:`write_behavior_dataset` writes."""
    data = check_record(data, "data", keys=(*_ARRAYS, "params"))
    params = check_record(data["params"], "data['params']", keys=("seed", "sumo_version"))
    check_json(params, "data['params']")  # the manifest records them
    return data


def write_behavior_dataset(data, directory=None):
    """Write a behavior data set, its SUMO inputs and the manifest into ``directory``.

    A variant other than the shipped one (``data.params["variant"]``) writes
    only its own file and its own manifest section (the SUMO inputs are the
    shipped set's); the shipped set's files and keys are left as they are.

    Parameters
    ----------
    data : sklearn.utils.Bunch
        As returned by :func:`topotrack.simulation.generate_behavior_dataset`.
    directory : path-like, optional
        Target folder (created); default ``topotrack.paths.DATA_DIR``.

    Returns
    -------
    dict
        The manifest written to ``<directory>/manifest.json`` (all of it).
    """
    from .paths import DATA_DIR
    from .simulation.network import build_grid_network, build_intersection_network
    from .simulation.run import GRID, behavior_sumo_options, write_sumo_config

    data = _check_dataset(data)
    out = check_path(directory, "directory", default=DATA_DIR)
    out.mkdir(parents=True, exist_ok=True)
    arrays = {name: data[name] for name in _ARRAYS}
    arrays["target_names"] = np.asarray(data["target_names"], dtype="U16")
    variant = data["params"].get("variant", "shipped")
    if variant != "shipped":
        spec = _variant(variant)
        path = out / spec["file"]
        _write_npz(path, arrays)
        section = {
            "description": f"topotrack SUMO behavior data, variant {variant!r} (same recipe, "
                           "other driver laws); regenerate with the command below",
            "command": spec["command"],
            "default_seed": data["params"]["seed"],
            "sumo_version": data["params"]["sumo_version"],
            "generator": data["params"],
            "events": _events(data),
            "file": spec["file"],
            "sha256": file_sha256(path),
            "bytes": path.stat().st_size,
        }  # fmt: skip
        return update_manifest_section(spec["section"], section, out)
    _write_npz(out / BEHAVIOR_FILE, arrays)
    net = build_grid_network(out, **GRID)
    cfg = write_sumo_config(out / "behavior.sumocfg", net, behavior_sumo_options())
    inter = build_intersection_network(out)
    for aux in ("intersection.nod.xml", "intersection.edg.xml"):
        (out / aux).unlink(missing_ok=True)
    files = {}
    for path in (out / BEHAVIOR_FILE, net, cfg, inter):
        files[path.name] = {"sha256": file_sha256(path), "bytes": path.stat().st_size}
    manifest = {
        "description": "topotrack SUMO data; regenerate with the command below",
        "command": REGENERATE_COMMAND,
        "default_seed": data["params"]["seed"],
        "sumo_version": data["params"]["sumo_version"],
        "generator": data["params"],
        "events": _events(data),
        "files": files,
    }
    # sections of other files (update_manifest_section) survive a regeneration
    old = _read_manifest(out)
    manifest.update({k: v for k, v in old.items() if k not in _DATASET_KEYS})
    _write_manifest(out, manifest)
    return manifest


def load_behavior_dataset(data_dir=None, *, verify=True, variant="shipped"):
    """Load a SUMO behavior data set, checking its SHA-256 first.

    Parameters
    ----------
    data_dir : path-like, optional
        Folder holding ``behavior.npz`` (or the variant's file) and
        ``manifest.json``; default ``topotrack.paths.DATA_DIR``.
    verify : bool, default=True
        Compare the file's SHA-256 with the manifest's.
    variant : {"shipped", "overlap"}, default="shipped"
        Which data set (:data:`VARIANTS`): the shipped one, or the one whose
        driver classes overlap in every SUMO parameter
        (:data:`topotrack.simulation.drivers.OVERLAP_DRIVER_CLASSES`).

    Returns
    -------
    sklearn.utils.Bunch
        ``positions`` (n_paths, n_samples, 3) float64 metres; ``times``
        (n_samples,) float64 seconds since each vehicle's insertion, shared by
        all paths; ``target`` (n_paths,) int64, 0 normal, 1 aggressive;
        ``target_names`` ``["normal", "aggressive"]``; ``driver_params`` a
        structured (n_paths,) array of each vehicle's drawn SUMO vType
        attributes (``speedFactor``, ``accel``, ``decel``, ``sigma``,
        ``tau``, ``minGap``, ``lcSpeedGain``, ``lcAssertive``);
        ``depart_times``, ``collisions``, ``teleports``,
        ``emergency_brakes``, ``complete`` per vehicle; ``sumo_seeds``;
        ``params`` (the generator's parameters, from the manifest);
        ``DESCR``.

    Raises
    ------
    FileNotFoundError
        If the data set or manifest is missing (the message says how to
        regenerate it).
    ChecksumError
        If the file's SHA-256 differs from the manifest's.
    ValueError
        If ``variant`` is not one of :data:`VARIANTS`.

    Examples
    --------
    >>> data = load_behavior_dataset()
    >>> data.positions.shape
    (1000, 360, 3)
    >>> data.target_names, int(data.target.sum())
    (['normal', 'aggressive'], 500)
    >>> load_behavior_dataset(variant="overlap").params["variant"]
    'overlap'
    """
    from sklearn.utils import Bunch

    from .simulation.run import describe

    verify = check_bool(verify, "verify")

    spec = _variant(variant)
    folder = data_folder(data_dir)
    hint = _regen_hint(data_dir, variant)
    path = folder / spec["file"]
    manifest_path = folder / MANIFEST_FILE
    for p in (path, manifest_path):
        if not p.exists():
            raise FileNotFoundError(f"{p} not found; {hint}")
    manifest = json.loads(manifest_path.read_text(encoding="utf-8"))
    if spec["section"] is None:
        section = manifest
        expected = manifest.get("files", {}).get(spec["file"], {}).get("sha256")
    else:
        if spec["section"] not in manifest:
            raise FileNotFoundError(
                f"{manifest_path} has no {spec['section']!r} section; {hint}")
        section = manifest[spec["section"]]
        expected = section.get("sha256")
    raw = path.read_bytes()
    if verify:
        got = hashlib.sha256(raw).hexdigest()
        if got != expected:
            raise ChecksumError(
                f"{path} has SHA-256 {got}, but {manifest_path} records {expected}: the file "
                f"is corrupt or stale; {hint}"
            )
    with np.load(io.BytesIO(raw), allow_pickle=False) as npz:
        fields = {name: npz[name] for name in _ARRAYS}
    fields["target_names"] = [str(s) for s in fields["target_names"]]
    params = section["generator"]
    return Bunch(**fields, params=params, DESCR=describe(params))


_LOADED_MODELS = {}


def load_behavior_models(data_dir=None, *, verify=True):
    """Load the tracker's behavior models from ``data_dir`` (default ``data/``), checked first.

    The file is ``behavior_model.npz`` with its training parameters in the ``behavior_model``
    section of ``manifest.json``; ``python -m topotrack behavior-model --regenerate`` rebuilds
    both (:mod:`topotrack.experiments.behavior_training`). The last file loaded is kept in
    memory (keyed by its bytes), so loops may call this freely.

    Raises
    ------
    FileNotFoundError
        If the file or its manifest section is missing.
    ChecksumError
        If the file's SHA-256 differs from its manifest section's.
    ValueError
        If the file is not a behavior model file.

    Examples
    --------
    >>> models = load_behavior_models()
    >>> models.get(features="persistence", window=10).n_samples
    21
    """
    from topotrack.behavior_model import BehaviorModels

    folder = data_folder(data_dir)
    if check_bool(verify, "verify"):
        path, raw = verify_manifest_file(BEHAVIOR_MODEL_KEY, folder)
    else:
        path = folder / BEHAVIOR_MODEL_FILE
        raw = path.read_bytes()
    key = (str(path), raw)
    if key not in _LOADED_MODELS:
        with np.load(io.BytesIO(raw), allow_pickle=False) as npz:
            arrays = {k: npz[k] for k in npz.files}
        _LOADED_MODELS.clear()
        _LOADED_MODELS[key] = BehaviorModels.from_arrays(arrays)
    return _LOADED_MODELS[key]


def max_speed_threshold_accuracy(positions, times, target):
    r"""Accuracy of the best single threshold on each path's maximum speed.

    Speeds are finite differences :math:`\|p(t_{j+1}) - p(t_j)\| / (t_{j+1} - t_j)`;
    the rule "aggressive iff :math:`\max_j v_j > c`" is scored at every
    midpoint :math:`c` between sorted maxima and the best accuracy returned
    (an in-sample upper bound of what the maximum speed alone can do).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(3.0)
    >>> p = np.zeros((2, 3, 3)); p[1, :, 0] = [0.0, 2.0, 4.0]
    >>> max_speed_threshold_accuracy(p, t, np.array([0, 1]))
    1.0
    """
    positions = check_array(positions, "positions", ndim=3)
    times = check_increasing(times, "times", min_size=2)
    if positions.shape[1] != times.size or positions.shape[2] not in (2, 3) or \
            positions.shape[0] == 0:
        raise ParameterError(f"positions must have shape (n_paths >= 1, {times.size}, 2 or 3) "
                             f"for {times.size} times, got shape {positions.shape}")  # fmt: skip
    v = np.linalg.norm(np.diff(positions, axis=1), axis=2) / np.diff(times)
    n_wrong = _fewest_threshold_errors(v.max(axis=1), target, direction="greater")
    return float((v.shape[0] - n_wrong) / v.shape[0])


def best_threshold_error(values, target, *, direction="both"):
    r"""In-sample error of the best single threshold on one feature.

    The rules ":math:`\hat y = 1` iff :math:`x > c`" (and, with
    ``direction="both"``, also ":math:`\hat y = 1` iff :math:`x \le c`")
    are scored at every :math:`c` between two distinct sorted values (and
    below and above all of them); the lowest error is returned. It is the
    best any single cut on this feature can do on these samples (an
    optimistic, in-sample figure).

    Parameters
    ----------
    values : (n,) array-like of float
        The feature, finite.
    target : (n,) array-like of {0, 1}
        Labels.
    direction : {"both", "greater"}, default="both"
        ``"greater"`` scores only "1 above the cut".

    Returns
    -------
    float

    Examples
    --------
    >>> best_threshold_error([1.0, 2.0, 3.0, 4.0], [0, 0, 1, 1])
    0.0
    >>> best_threshold_error([1.0, 2.0, 3.0, 4.0], [1, 1, 0, 0])
    0.0
    >>> best_threshold_error([1.0, 2.0, 3.0, 4.0], [1, 1, 0, 0], direction="greater")
    0.5
    >>> best_threshold_error([1.0, 1.0], [0, 1])  # a tie cannot be cut
    0.5
    """
    n = check_array(values, "values", ndim=1).size
    return float(_fewest_threshold_errors(values, target, direction=direction) / max(n, 1))


def _fewest_threshold_errors(values, target, *, direction):
    x = check_array(values, "values", ndim=1, min_size=1)
    y = check_labels(target, "target")
    if y.shape != x.shape:
        raise ParameterError(f"target must have one label per value, shape {x.shape}, got "
                             f"shape {y.shape}")  # fmt: skip
    if not np.isin(y, (0, 1)).all():
        raise ValueError(f"target must hold 0/1 labels, got {np.unique(y)!r}")
    if direction not in ("both", "greater"):
        raise ValueError(f"direction must be 'both' or 'greater', got {direction!r}")
    order = np.argsort(x, kind="stable")
    xs, ys = x[order], y[order]
    # cut after the k smallest (k = 0..n): "1 above" errs on the ones below and the zeros above
    ones_below = np.concatenate([[0], np.cumsum(ys == 1)])
    zeros_above = np.concatenate([[0], np.cumsum((ys == 0)[::-1])])[::-1]
    cuts = np.concatenate([[True], xs[1:] > xs[:-1], [True]])  # never between equal values
    wrong = (ones_below + zeros_above)[cuts]
    if direction == "both":
        wrong = np.minimum(wrong, x.size - wrong)
    return int(wrong.min())


def driver_param_separability(data):
    """Best single-threshold error of each drawn SUMO driver parameter of a data set.

    Parameters
    ----------
    data : sklearn.utils.Bunch
        A behavior data set (``driver_params``, ``target``).

    Returns
    -------
    dict of str to float
        :func:`best_threshold_error` (both directions) of every field of
        ``data.driver_params``, in their order.
    """
    data = check_record(data, "data", keys=("driver_params", "target"))
    params = data["driver_params"]
    return {name: best_threshold_error(params[name], data["target"])
            for name in params.dtype.names}  # fmt: skip
