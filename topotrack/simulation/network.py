"""SUMO road networks: the city grid of the behavior data set and the single intersection.

Both are built with SUMO's own tools (``netgenerate``, ``netconvert``) into a
folder of the caller's choice; the files are reproducible byte for byte (SUMO's
dated header comment is removed).
"""

import re

from topotrack._validation import ParameterError, check_integer, check_path, check_positive

from ._sumo import run_tool, strip_header

__all__ = ["build_grid_network", "build_intersection_network", "INTERSECTION_TLS"]

INTERSECTION_TLS = "C"
"""Id of the traffic light (and junction) at the centre of the intersection network."""


def build_grid_network(
    directory, *, n_junctions=7, block_length=250.0, lanes=2, speed=13.89, name="city"
):
    """Build a square city grid with a traffic light at every junction.

    ``netgenerate --grid`` with ``n_junctions`` x ``n_junctions`` junctions
    ``block_length`` metres apart, every street ``lanes`` lanes per direction
    with speed limit ``speed`` (m/s; 13.89 m/s = 50 km/h), every junction
    signalized (SUMO's default static programs), no turnarounds.

    Parameters
    ----------
    directory : path-like
        Existing folder that receives ``<name>.net.xml``.
    n_junctions : int, default=7
        Junctions per side (at least 3).
    block_length : float, default=250.0
        Distance between neighbouring junctions, metres.
    lanes : int, default=2
        Lanes per direction.
    speed : float, default=13.89
        Speed limit, m/s.
    name : str, default="city"
        File stem.

    Returns
    -------
    pathlib.Path
        The network file.
    """
    n = check_integer(n_junctions, "n_junctions", minimum=3)
    length = check_positive(block_length, "block_length")
    lanes = check_integer(lanes, "lanes", minimum=1)
    speed = check_positive(speed, "speed")
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9_.-]+", name):
        raise ParameterError(f"name must be a plain file name stem, got {name!r}")
    directory = check_path(directory, "directory")
    directory.mkdir(parents=True, exist_ok=True)
    out = directory / f"{name}.net.xml"
    run_tool(
        "netgenerate",
        [
            "--grid", "--grid.number", str(n), "--grid.length", repr(length),
            "--default.lanenumber", str(lanes), "--default.speed", repr(speed),
            "--default-junction-type", "traffic_light", "--no-turnarounds", "true",
            "--seed", "0", "--no-warnings", "true", "-o", str(out),
        ],
    )  # fmt: skip
    strip_header(out)
    return out


def build_intersection_network(
    directory, *, approach_length=300.0, exit_length=1000.0, lanes=2, speed=13.89,
    name="intersection",
):  # fmt: skip
    """Build one signalized four-way intersection centred on the origin.

    Junction ``C`` at :math:`(0, 0)` is a traffic light (id
    :data:`INTERSECTION_TLS`); the west arm ``W`` is ``approach_length``
    metres long, the north, east and south arms ``exit_length``. Every arm has
    ``lanes`` lanes each way; coordinates are not shifted
    (``--offset.disable-normalization``), so SUMO's frame *is* the local
    east-north frame centred on the intersection. Edge ids: ``W2C`` (the
    approach), ``C2E``, ``C2N``, ``C2S`` (the exits) and their reverses.

    Returns
    -------
    pathlib.Path
        The network file ``<directory>/<name>.net.xml``.
    """
    a = check_positive(approach_length, "approach_length")
    e = check_positive(exit_length, "exit_length")
    lanes = check_integer(lanes, "lanes", minimum=1)
    speed = check_positive(speed, "speed")
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9_.-]+", name):
        raise ParameterError(f"name must be a plain file name stem, got {name!r}")
    directory = check_path(directory, "directory")
    directory.mkdir(parents=True, exist_ok=True)
    nodes = directory / f"{name}.nod.xml"
    edges = directory / f"{name}.edg.xml"
    ends = {"W": (-a, 0.0), "E": (e, 0.0), "N": (0.0, e), "S": (0.0, -e)}
    node_lines = ['    <node id="C" x="0.0" y="0.0" type="traffic_light"/>']
    edge_lines = []
    for arm, (x, y) in ends.items():
        node_lines.append(f'    <node id="{arm}" x="{x!r}" y="{y!r}" type="priority"/>')
        for src, dst in ((arm, "C"), ("C", arm)):
            edge_lines.append(
                f'    <edge id="{src}2{dst}" from="{src}" to="{dst}" numLanes="{lanes}" '
                f'speed="{speed!r}"/>'
            )
    nodes.write_text("<nodes>\n" + "\n".join(node_lines) + "\n</nodes>\n", encoding="utf-8")
    edges.write_text("<edges>\n" + "\n".join(edge_lines) + "\n</edges>\n", encoding="utf-8")
    out = directory / f"{name}.net.xml"
    run_tool(
        "netconvert",
        [
            "--node-files", str(nodes), "--edge-files", str(edges),
            "--offset.disable-normalization", "true", "--no-turnarounds", "true",
            "--no-warnings", "true", "-o", str(out),
        ],
    )  # fmt: skip
    strip_header(out)
    return out
