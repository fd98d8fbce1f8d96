"""Synthetic worlds that look like SemanticKITTI to every later stage.

- :mod:`town`       procedural towns (``town1`` trains, ``town2`` is held out; any seed from the CLI)
- :mod:`twin`       digital twins of KITTI 00-10: roads that follow the real trajectory
- :mod:`scenery`    labelled world geometry from a road graph (ground, class raster, meshes)
- :mod:`lidar`      simulated HDL-64E on open3d's RaycastingScene (the only module importing open3d)
- :mod:`writer`     KITTI-layout writer
- :mod:`build`      ``ensure_twin`` / ``ensure_town``: build on first use into the cache

Each world's ground-truth road graph (:mod:`kitti_lang.truth`) is written beside its scans. Nothing is imported
here; the modules load on use (open3d is heavy).
"""
