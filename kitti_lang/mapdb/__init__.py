"""Registered semantic point-cloud database of a sequence: build (cached), open, query at any (x, y, yaw).

    from kitti_lang.mapdb import MapDB
    db = MapDB.for_sequence(seq, info, poses="gt")       # builds into cache_dir()/mapdb on first use
    pts, cls = db.query(x, y, yaw, spec)                  # ego-frame points in the BEV window
    img = db.bev(x, y, yaw, spec)                          # (H, W) uint8 channel image, ~1 ms

Layering: ``bev`` (grid, projection) < ``mapdb`` (uses BevSpec for its windows) < replay.
"""

from kitti_lang.mapdb.build import BuildPlan, build_db, build_from_plan, default_db_root, plan_for_sequence
from kitti_lang.mapdb.settings import MapDBSettings
from kitti_lang.mapdb.store import MapDB, perturb

__all__ = ["BuildPlan", "MapDB", "MapDBSettings", "build_db", "build_from_plan", "default_db_root", "perturb",
           "plan_for_sequence"]
