"""Digital twins: the road graph follows the real trajectory; the written twin replays the real poses."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kitti_lang.config import bundled_kitti_dir
from kitti_lang.data.kitti import KittiSequence, read_calib, read_poses
from kitti_lang.frames import cam2world_to_velo2world
from kitti_lang.synth.build import build_twin
from kitti_lang.truth.roadgraph import RoadGraph
from kitti_lang.synth.scenery import SENSOR_HEIGHT, GroundModel
from kitti_lang.synth.twin import TwinSettings, twin_road_graph


def _velo2world(seq: str) -> np.ndarray:
    b = bundled_kitti_dir()
    return cam2world_to_velo2world(read_poses(b / "poses" / f"{seq}.txt"), read_calib(b / "sequences" / seq / "calib.txt")["Tr"])


@pytest.fixture(scope="module")
def graph00():
    V = _velo2world("00")
    return V, twin_road_graph(V, TwinSettings(), 0, {"seq": "00"})


def test_twin_00_roads_follow_the_trajectory(graph00):
    V, g = graph00
    xy = V[:, :2, 3]
    near = g.nearest_road(xy)
    half = np.array([g.roads[int(r)].width / 2 for r in near.road])
    # the car drives on the right half of a two-lane road: ~1.6 m right of the centreline
    assert np.median(near.offset) == pytest.approx(-TwinSettings().lane_width / 2, abs=0.4)
    assert np.mean(near.distance < half + 0.5) > 0.97
    # revisited streets are one road, not two: away from junctions, one road centreline runs along the car
    X, ids, _, ang, tree = g._samples
    nodes = np.array([[n.x, n.y] for n in g.nodes.values()])
    away = np.array([np.hypot(*(nodes - p).T).min() > 20 for p in near.foot])
    heading = np.arctan2(*np.gradient(xy, axis=0).T[::-1])
    counts = []
    for p, h in zip(near.foot[away][::10], heading[away][::10]):
        js = tree.query_ball_point(p, 5.0)
        par = [ids[j] for j in js if abs(math.cos(ang[j] - h)) > 0.9]
        counts.append(len(set(par)))
    assert np.mean(np.array(counts) == 1) > 0.97
    traj_len = sum(r.length for r in g.roads.values() if r.kind == "trajectory")
    assert traj_len < 0.9 * float(np.linalg.norm(np.diff(xy, axis=0), axis=1).sum())


def test_twin_00_has_a_junction_at_every_turn(graph00):
    V, g = graph00
    s = g.summary()
    assert s["junctions"] >= 25 and s["junctions_4way"] >= 3 and s["traffic_lights"] >= 1
    xy = V[:, :2, 3]
    d = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))]
    h = np.unwrap(np.arctan2(*np.gradient(xy, axis=0).T[::-1]))
    J = np.array([[g.nodes[j].x, g.nodes[j].y] for j in g.junction_ids()])
    turns = 0
    for i in range(0, len(xy), 5):
        a, b = np.searchsorted(d, d[i] - 15), min(len(xy) - 1, np.searchsorted(d, d[i] + 15))
        if abs(h[b] - h[a]) > math.radians(70) and d[i] > 20:
            turns += 1
            assert np.hypot(*(J - xy[i]).T).min() < 25.0, f"turn at frame {i} {xy[i].round(1)} has no junction"
    assert turns > 10


def test_twin_04_written_twin_replays_the_real_drive(tmp_path):
    rep = build_twin("04", tmp_path, slice(0, 271, 30), seed=0)
    b = bundled_kitti_dir()
    assert (tmp_path / "poses" / "04.txt").read_bytes() == (b / "poses" / "04.txt").read_bytes()
    assert (tmp_path / "sequences/04/times.txt").read_bytes() == (b / "sequences/04/times.txt").read_bytes()
    assert (tmp_path / "sequences/04/calib.txt").read_bytes() == (b / "sequences/04/calib.txt").read_bytes()
    seq = KittiSequence(tmp_path, "04", allow_bundled=False)
    assert seq.frames.tolist() == list(range(0, 271, 30)) == rep.frames_written
    assert seq.is_partial and seq.n_frames == 271
    V = seq.velo2world("gt")
    assert np.allclose(V, _velo2world("04"))
    g = RoadGraph.load(seq.seq_dir / "roadgraph.json")
    assert g.meta["kind"] == "twin" and g.summary()["junctions"] >= 2
    # scans look like KITTI HDL-64E scans: ~120k points, all classes of a street scene, labels per point
    n = [len(seq.scan(f)) for f in seq.frames]
    assert all(100_000 < k < 131_000 for k in n)
    seen = set()
    for f in seq.frames:
        sem, inst = seq.labels(f)
        seen |= set(np.unique(sem).tolist())
        assert set(np.unique(inst[sem == 10]).tolist()) - {0}  # cars have instance ids
    assert {40, 48, 50, 70, 10, 80} <= seen


@pytest.mark.parametrize("seq", ["00", "04"])
def test_twin_sensor_sits_on_the_ground(seq):
    from kitti_lang.synth.build import sensor_on_ground

    V = _velo2world(seq)
    g = twin_road_graph(V, TwinSettings(), 0, {})
    ground = GroundModel.from_poses(V, g.bounds(margin=20))
    sim, shift = sensor_on_ground(V, ground)
    contact = sim[:, :3, 3] - SENSOR_HEIGHT * sim[:, :3, 2]
    assert np.abs(ground.height(contact[:, :2]) - contact[:, 2]).max() < 1e-6
    assert np.allclose(sim[:, :2, :], V[:, :2, :]) and np.allclose(sim[:, :3, :3], V[:, :3, :3])
    # the ground follows the drive: the shift is a few cm except where passes disagree in height
    assert np.median(np.abs(shift)) < 0.03
    if seq == "04":  # a single straight pass
        assert np.abs(shift).max() < 0.15


def test_kiss_icp_tracks_a_twin(tmp_path):
    """KISS-ICP on consecutive simulated scans follows the twin's ground truth (the full >300 m check,
    0.1 % drift, is in benchmarks/bench_synth.py). A flat or featureless world makes ICP stand still."""
    from kitti_lang.data.poses import kiss_icp_poses

    build_twin("00", tmp_path, slice(0, 40), workers=1)
    seq = KittiSequence(tmp_path, "00")
    est, rep = kiss_icp_poses(seq, use_cache=False)
    gt = seq.velo2world("gt")[:40]
    travelled = np.linalg.norm(gt[-1, :3, 3] - gt[0, :3, 3])
    assert travelled > 25
    assert np.linalg.norm(est[39, :3, 3] - gt[39, :3, 3]) < 0.03 * travelled
    assert rep.ate_rmse_m < 0.2


def test_a_street_profile_keeps_the_clean_twins_road_network():
    """The residential street of the KITTI-like profile (wider lanes, the car 1.25 m right of the centre) changes
    the cross-section, not where the streets are: same junctions, side streets and ids as the clean twin of 08
    (before, the 0.4 m other centre offset re-drew every side street: 42 junctions instead of 40, and annotated
    routes such as 08-r03 named junctions that the KITTI-like twin did not have)."""
    from kitti_lang.replay.annotations import load_annotations
    from kitti_lang.replay.drivable import check_annotations

    V = _velo2world("08")
    clean = twin_road_graph(V, TwinSettings(), 0, {})
    street = TwinSettings(lane_width=3.75, ego_offset=1.25, parking_share=0.95, sidewalk=(1.2, 2.0))
    g = twin_road_graph(V, street, 0, {})
    assert g.nodes.keys() == clean.nodes.keys() and g.junction_ids() == clean.junction_ids()
    assert all((r.u, r.v, r.kind) == (clean.roads[k].u, clean.roads[k].v, clean.roads[k].kind) for k, r in g.roads.items())
    moved = [math.hypot(n.x - clean.nodes[k].x, n.y - clean.nodes[k].y) for k, n in g.nodes.items()]
    assert max(moved) <= 0.375 + 1e-6
    xy = V[:, :2, 3]
    # the car drives the profile's offset right of the (moved) centreline, as before
    assert np.median(g.nearest_road(xy).offset) == pytest.approx(-1.25, abs=0.1)
    assert np.median(clean.nearest_road(xy).offset) == pytest.approx(-1.625, abs=0.1)
    assert [r.lane_width for r in g.roads.values()] == [3.75] * len(g.roads)
    assert check_annotations(load_annotations("08"), xy, g) == []


def test_one_point_ground_height_is_bit_for_bit_the_array_height():
    # GroundModel.height_at (the scenery layers' one-point lookups) must give the bytes of height(): the twins'
    # worlds, and so every cached twin, depend on it
    from kitti_lang.synth.scenery import GroundModel

    rng = np.random.default_rng(5)
    g = GroundModel(-37.3, 12.9, 4.0, rng.normal(0, 3, (40, 60)))
    pts = np.r_[rng.uniform([-60, 0], [260, 190], (2000, 2)),  # inside, and beyond every edge (clamped)
                [[-37.3, 12.9], [-37.3 + 4.0 * 59, 12.9 + 4.0 * 39], [1e6, -1e6]]]
    for p in pts:
        a, b = g.height_at(p), g.height(p[None])[0]
        assert a.tobytes() == b.tobytes() and type(a) is type(b)
    p32 = pts[0].astype(np.float32)  # other dtypes take the array path
    assert g.height_at(p32).tobytes() == g.height(p32[None])[0].tobytes()


def test_graph_builder_samples_follow_road_edits():
    # samples() keeps each road's resampling while the road keeps its pts array; edits give new arrays
    from kitti_lang.synth.graphbuild import GraphBuilder
    from kitti_lang.truth.polyline import resample_polyline

    b = GraphBuilder({"width": 7.0, "lanes": 2, "lane_width": 3.25})
    u, v, w = b.add_node([0.0, 0.0]), b.add_node([100.0, 0.0]), b.add_node([100.0, 80.0])
    b.add_road(u, v, [[50.0, 5.0]])
    b.add_road(v, w, [])

    def fresh():
        return np.concatenate([resample_polyline(r["pts"], 2.0) for r in b.roads.values()])

    assert np.array_equal(b.samples(2.0)[0], fresh())
    b.move_node(v, [110.0, 10.0])
    b.split(0, [30.0, 3.0])
    assert np.array_equal(b.samples(2.0)[0], fresh())
