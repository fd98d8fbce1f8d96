"""The ground truth of a synthetic world: its *answer key*, never seen by the replay loop.

- :mod:`roadgraph`  the road graph (roads, junctions, branches left / straight / right, junction passages of a
                    drive), its JSON file beside the scans and :func:`load_road_graph`
- :mod:`labels`     what the graph says around one pose: the lane, the next junction, the route of each option,
                    the ground-truth waypoint of a token and the scene labels (waypoint training labels, metrics)
- :mod:`polyline`   polyline helpers: lengths, resampling, normals, the one point-to-polyline projection

Used by what may know the truth: the world builders (``synth``), the waypoint datasets and metrics, route
annotation and the evaluation. The replay meets the ground truth only through its judge
(:mod:`kitti_lang.replay.judge`: the annotated route, and :mod:`polyline` for its distance), never through the
road graph or the labels (import-linter contracts in pyproject.toml). Importing :mod:`polyline` loads nothing
else: the names below load their module on first use.
"""

_EXPORTS = {"Branch": "roadgraph", "JunctionPassage": "roadgraph", "NearestRoad": "roadgraph", "Node": "roadgraph",
            "Road": "roadgraph", "RoadGraph": "roadgraph", "load_road_graph": "roadgraph", "road_graph_path": "roadgraph"}

__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name in _EXPORTS:
        import importlib

        return getattr(importlib.import_module(f"kitti_lang.truth.{_EXPORTS[name]}"), name)
    raise AttributeError(f"module 'kitti_lang.truth' has no attribute {name!r}")
