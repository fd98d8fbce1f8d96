"""The map database on synthetic worlds (a digital twin of KITTI 00 and a procedural town): BEV road cells
agree with the world's road graph (its answer key)."""

from __future__ import annotations

import numpy as np
import pytest

from kitti_lang.bev import BevSpec
from kitti_lang.data.kitti import KittiSequence
from kitti_lang.data.labels import CHANNEL_INDEX
from kitti_lang.frames import ego2world_points_2d
from kitti_lang.mapdb import MapDB, perturb

CH = CHANNEL_INDEX
FRAMES = slice(0, 120, 10)  # 12 simulated scans: the first ~100 m of the drive
WORLDS = {"twin": "00", "town": "town2"}


@pytest.fixture(scope="module", params=list(WORLDS))
def twin(request, tmp_path_factory):
    from kitti_lang.sources import SourceInfo
    from kitti_lang.synth import build
    from kitti_lang.truth import load_road_graph

    kind, name = request.param, WORLDS[request.param]
    root = tmp_path_factory.mktemp(kind)
    if kind == "twin":
        build.build_twin(name, root, FRAMES, seed=0)
    else:
        build.build_town(name, root, frames=FRAMES)
    seq = KittiSequence(root, name)
    info = SourceInfo(kind, name, root, "cache", f"test {kind}")
    db = MapDB.for_sequence(seq, info, poses="gt", db_root=tmp_path_factory.mktemp("mapdb"))
    return db, load_road_graph(seq)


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
    assert db.source_kind in WORLDS and db.meta["source"]["kind"] == db.source_kind
    assert db.frames.tolist() == list(range(0, 120, 10))


def test_bev_road_agrees_with_the_road_graph_at_recorded_and_virtual_poses(twin):
    db, graph = twin
    spec = BevSpec()
    rng = np.random.default_rng(0)
    for f in (0, 20, 40, 60, 80, 110):
        base = db.frame_pose2d(f)
        for pose in (base, perturb(base, rng.uniform(-3, 3), rng.uniform(-1.5, 1.5), np.deg2rad(rng.uniform(-20, 20)))):
            frac, n_seen, n_road = _agreement(db, graph, pose, spec)
            assert n_road > 1000 and n_seen > 0.6 * n_road, (f, n_seen, n_road)
            assert frac >= 0.95, (f, pose, frac)


def test_unseen_world_stays_unlabelled(twin):
    db, _ = twin
    spec = BevSpec()
    x, y, yaw = db.frame_pose2d(110)
    ahead = perturb((x, y, yaw), 60.0, 0.0, 0.0)  # 60 m past the last registered scan: never seen
    img = db.bev(*ahead, spec)
    assert (img == 0).mean() > 0.9
