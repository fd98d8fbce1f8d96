"""The shipped CNN-D on real labelled BEVs of KITTI 00 (../shared/kitti/drive00, frames 0-2, SemanticKITTI
labels, ground-truth poses): the straight-on waypoint lies on real road cells at every heading within
+-60 deg of the recorded one, and the scene head reads no junction (the drive's first junction is ~85 m on)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.ndimage import distance_transform_edt

from kitti_lang.data.kitti import KittiSequence
from kitti_lang.data.labels import CHANNEL_INDEX
from kitti_lang.mapdb import MapDB, build_db, perturb

from tests.conftest import SHARED_KITTI

HEADINGS = range(-60, 61, 15)
DRIVABLE = (CHANNEL_INDEX["road"], CHANNEL_INDEX["lane_marking"])


@pytest.fixture(scope="module")
def views(tmp_path_factory):
    from kitti_lang.waypoint import WaypointPredictor

    root = SHARED_KITTI / "drive00"
    if not (root / "sequences" / "00" / "labels").is_dir():
        pytest.fail(f"real KITTI drive not found at {root}")
    db = MapDB.open(build_db(KittiSequence(root, "00"), "gt", [0, 1, 2], db_root=tmp_path_factory.mktemp("db")))
    wgn = WaypointPredictor.load("cnn-d")
    out = []
    for f in (0, 1, 2):
        for h in HEADINGS:
            bev = db.bev(*perturb(db.frame_pose2d(f), 0.0, 0.0, math.radians(h)), wgn.spec)
            out.append((f, h, bev, wgn.predict_tokens(bev, ["NL", "NR"])))
    return wgn.spec, out


def test_straight_on_waypoint_lies_on_real_road(views):
    spec, vs = views
    off = []
    for f, h, bev, preds in vs:
        road = np.isin(bev, DRIVABLE)
        dist = distance_transform_edt(~road) * spec.resolution  # metres to the nearest road cell
        for p in preds:
            r, c = spec.ego_xy_to_rowcol(p.waypoint_ego)
            assert spec.in_grid(np.array([r, c])) and road[r, c], (f, h, p.token, p.waypoint_ego)
            assert p.waypoint_ego[0] > 5.0, (f, h, p.token, p.waypoint_ego)  # ahead, not collapsed onto the car
            rm, cm = spec.ego_xy_to_rowcol(p.mean_ego)  # the network's own mean, before road snapping
            off.append(dist[rm, cm])
    # the network itself: its mean falls on, or between the scan lines of, the sparse real road (3 scans
    # leave gaps of a cell or two at 20-25 m): never farther than 1 m from a road cell
    assert max(off) <= 1.0, max(off)


def test_scene_head_reads_no_junction(views):
    _, vs = views
    junction = np.array([p.scene.junction_ahead for _, _, _, preds in vs for p in preds])
    straight = np.array([p.scene.straight for _, _, _, preds in vs for p in preds])
    assert junction.max() < 0.5, junction.max()
    assert straight.min() > 0.9  # the road goes on
