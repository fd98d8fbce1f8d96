"""The map database on a digital twin: BEV road cells agree with the twin's road graph (its answer key)."""

from __future__ import annotations

import numpy as np
import pytest

from kitti_lang.bev import BevSpec
from kitti_lang.data.kitti import KittiSequence
from kitti_lang.data.labels import CHANNEL_INDEX
from kitti_lang.frames import ego2world_points_2d
from kitti_lang.mapdb import MapDB, perturb

CH = CHANNEL_INDEX
TWIN_FRAMES = slice(0, 200, 10)  # 20 simulated scans along the first ~170 m of KITTI 00


@pytest.fixture(scope="module")
def twin(tmp_path_factory):
    build = pytest.importorskip("kitti_lang.synth.build", reason="the synthetic worlds (kitti_lang.synth) are not built yet")
    from kitti_lang.sources import SourceInfo
    from kitti_lang.synth.roadgraph import RoadGraph

    root = tmp_path_factory.mktemp("twin")
    build.build_twin("00", root, TWIN_FRAMES, seed=0)
    seq = KittiSequence(root, "00")
    info = SourceInfo("twin", "00", root, "cache", "test twin")
    db = MapDB.for_sequence(seq, info, poses="gt", db_root=tmp_path_factory.mktemp("mapdb"))
    graph = RoadGraph.load(root / "sequences" / "00" / "roadgraph.json")
    return db, graph


def _agreement(db, graph, pose, spec):
    img = db.bev(*pose, spec).ravel()
    observed = (db.occupancy(*pose, spec).sum(0) > 0).ravel()  # cells where the sensor saw something
    w = ego2world_points_2d(spec.cell_centres_ego().reshape(-1, 2), *pose)
    on_road = graph.road_mask(w[:, 0], w[:, 1])
    road = (img == CH["road"]) | (img == CH["lane_marking"])
    sel = on_road & observed
    return road[sel].mean(), sel.sum(), on_road.sum()


def test_twin_database_records_its_source(twin):
    db, _ = twin
    assert db.source_kind == "twin" and db.meta["source"]["kind"] == "twin"
    assert db.frames.tolist() == list(range(0, 200, 10))


def test_bev_road_agrees_with_the_road_graph_at_recorded_and_virtual_poses(twin):
    db, graph = twin
    spec = BevSpec()
    rng = np.random.default_rng(0)
    for f in (0, 40, 80, 120, 160, 190):
        base = db.frame_pose2d(f)
        for pose in (base, perturb(base, rng.uniform(-3, 3), rng.uniform(-1.5, 1.5), np.deg2rad(rng.uniform(-20, 20)))):
            frac, n_seen, n_road = _agreement(db, graph, pose, spec)
            assert n_road > 1000 and n_seen > 0.6 * n_road, (f, n_seen, n_road)
            assert frac >= 0.95, (f, pose, frac)


def test_unseen_world_stays_unlabelled(twin):
    db, _ = twin
    spec = BevSpec()
    x, y, yaw = db.frame_pose2d(190)
    ahead = perturb((x, y, yaw), 60.0, 0.0, 0.0)  # 60 m past the last registered scan: never seen
    img = db.bev(*ahead, spec)
    assert (img == 0).mean() > 0.9
