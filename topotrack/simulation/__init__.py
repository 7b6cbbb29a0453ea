"""SUMO simulations through libsumo: networks, driver types, runs and recordings.

Two products: the behavior data set of normal and aggressive drivers
(:func:`generate_behavior_dataset`, shipped in ``data/`` and loaded by
:func:`topotrack.datasets.load_behavior_dataset`) and the tracker's
intersection trials (:func:`intersection_scenario`).

libsumo runs one simulation per process; every run here holds
:data:`~topotrack.simulation._sumo.LIBSUMO_LOCK`, and parallel generation uses
worker processes.
"""

from .drivers import CLASS_NAMES, DRIVER_CLASSES, DRIVER_PARAM_NAMES, draw_driver_params
from .intersection import IntersectionTrial, intersection_scenario
from .network import build_grid_network, build_intersection_network
from .run import DEFAULT_SEED, generate_behavior_dataset

__all__ = [
    "CLASS_NAMES",
    "DEFAULT_SEED",
    "DRIVER_CLASSES",
    "DRIVER_PARAM_NAMES",
    "IntersectionTrial",
    "build_grid_network",
    "build_intersection_network",
    "draw_driver_params",
    "generate_behavior_dataset",
    "intersection_scenario",
]
