"""Synthetic worlds that look like SemanticKITTI to every later stage.

- :mod:`roadgraph`  ground-truth road graph (JSON beside each synthetic sequence) and its queries
- :mod:`town`       procedural towns (``town1`` trains, ``town2`` is held out; any seed from the CLI)
- :mod:`twin`       digital twins of KITTI 00-10: roads that follow the real trajectory
- :mod:`scenery`    labelled world geometry from a road graph (ground, class raster, meshes)
- :mod:`lidar`      simulated HDL-64E on open3d's RaycastingScene (the only module importing open3d)
- :mod:`writer`     KITTI-layout writer
- :mod:`build`      ``ensure_twin`` / ``ensure_town``: build on first use into the cache

Only ``roadgraph`` is imported here; the rest load on use (open3d is heavy).
"""

from kitti_lang.synth.roadgraph import Branch, NearestRoad, Node, Passage, Road, RoadGraph

__all__ = ["Branch", "NearestRoad", "Node", "Passage", "Road", "RoadGraph"]
