"""topotrack: topological and statistical behavior classifiers for tracking.

The reference implementation of Bendich, Chin, Clarke, deSena, Harer, Munch,
Newman, Porter, Rouse, Strawn and Watkins, "Topological and Statistical
Behavior Classifiers for Tracking Applications".

Data flow one way through the modules::

    simulation -> behavior -> persistence -> features -> models -> tracking

Submodules are imported on demand (``import topotrack.persistence``); the
package namespace itself stays thin.
"""

__version__ = "0.1.0"

__all__ = [
    "__version__",
    "behavior",
    "datasets",
    "distances",
    "experiments",
    "features",
    "models",
    "paths",
    "persistence",
    "plotting",
    "simulation",
    "tracking",
]
