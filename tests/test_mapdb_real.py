"""The map database on the real labelled scans of KITTI 00 (../shared/kitti/scans, ground-truth poses)."""

from __future__ import annotations

import json
import os
import time

import numpy as np
import pytest

from kitti_lang.bev import BevSpec, project, project_classes
from kitti_lang.data.kitti import KittiSequence
from kitti_lang.data.labels import CHANNEL_INDEX, MOVING_CLASSES
from kitti_lang.errors import DataError
from kitti_lang.frames import cam2world_to_velo2world, world2ego_points_2d
from kitti_lang.mapdb import MapDB, MapDBSettings, build_db, build_from_plan, perturb, plan_for_sequence

CH = CHANNEL_INDEX


@pytest.fixture(scope="module")
def seq(real_root):
    return KittiSequence(real_root, "00")


@pytest.fixture(scope="module")
def db(seq, tmp_path_factory) -> MapDB:
    return MapDB.open(build_db(seq, "gt", db_root=tmp_path_factory.mktemp("mapdb")))


def _poses(db):
    x, y, yaw = db.frame_pose2d(0)
    return [(x, y, yaw), perturb((x, y, yaw), 1.3, -0.7, 0.4), perturb((x, y, yaw), 4.0, 2.5, -1.1),
            perturb((x, y, yaw), -3.0, 0.0, np.pi), (17.77, -9.1, 2.2)]


def test_registers_the_labelled_frames_with_gt_poses(db, seq):
    assert db.frames.tolist() == [0, 1, 2]  # scans 3-5 have no labels: skipped, and counted
    m = db.meta
    assert m["frames"]["unlabelled"] == 3 and m["poses"] == "gt" and m["source"] == {}
    assert m["inputs"]["kind"] == "kitti" and m["settings"]["voxel_size"] == 0.2
    T = cam2world_to_velo2world(seq.cam2world_gt, seq.velo2cam)
    assert np.allclose(db.frame_pose2d(2), (T[2, 0, 3], T[2, 1, 3], np.arctan2(T[2, 1, 0], T[2, 0, 0])))
    xyz, cls, _ = db.points_world()
    assert not (set(np.unique(cls).tolist()) & (set(MOVING_CLASSES) | {1}))  # moving objects and outliers dropped
    x0, y0, x1, y1 = db.bounds
    assert x0 < -30 and x1 > 30 and y0 < -20 and y1 > 20


def test_voxels_hold_the_majority_class(db, seq):
    """Independent reference: float64 registration, dict-free numpy majority per 0.2 m voxel."""
    s = db.settings
    T = cam2world_to_velo2world(seq.cam2world_gt, seq.velo2cam)
    P, L = [], []
    for f in (0, 1, 2):
        pts = seq.scan(f)[:, :3].astype(np.float64)
        lab = seq.labels(f)[0].astype(np.int64)
        r = np.linalg.norm(pts, axis=1)
        keep = (r >= s.min_range) & (r <= s.max_range) & ~np.isin(lab, s.drop_classes)
        P.append(pts[keep] @ T[f, :3, :3].T + T[f, :3, 3])
        L.append(lab[keep])
    P, L = np.concatenate(P), np.concatenate(L)
    k = np.floor(P / s.voxel_size).astype(np.int64)
    vk = ((k[:, 0] + 2**19) * 2**20 + (k[:, 1] + 2**19)) * 2**14 + (k[:, 2] + 2**13)
    ukl, cnt = np.unique(vk * 512 + L, return_counts=True)
    v, lab = ukl // 512, ukl % 512
    o = np.lexsort((np.where(lab == 0, 999, lab), -cnt, v))  # most points first; ties: lower id, unlabeled last
    first = o[np.r_[True, v[o][1:] != v[o][:-1]]]
    ref = dict(zip(v[first].tolist(), lab[first].tolist()))
    xyz, cls, _ = db.points_world()
    kd = np.floor(np.asarray(xyz, np.float64) / s.voxel_size).astype(np.int64)
    dk = (((kd[:, 0] + 2**19) * 2**20 + (kd[:, 1] + 2**19)) * 2**14 + (kd[:, 2] + 2**13)).tolist()
    assert len(dk) == len(set(dk))  # one point per voxel, at its centre
    assert abs(len(dk) - len(ref)) <= 2e-3 * len(ref)  # float32 vs float64 registration moves a few boundary points
    same = np.array([ref.get(a, -1) == int(c) for a, c in zip(dk, cls)])
    assert same.mean() > 0.995, same.mean()
    # and a mixed voxel is never an averaged label: every class in the map is a real SemanticKITTI class
    from kitti_lang.data.labels import SEMANTIC_KITTI_CLASSES
    assert set(np.unique(cls).tolist()) <= set(SEMANTIC_KITTI_CLASSES)


def test_bev_at_frame0_has_road_ahead_and_structure_beside(db):
    spec = BevSpec()
    img = db.bev(*db.frame_pose2d(0), spec)
    oh = project_classes(*db.query(*db.frame_pose2d(0), spec), spec)
    assert (oh == img).mean() > 0.97  # same image from the query's float32 points (lattice-aligned pose)
    cells = spec.cell_centres_ego()
    x, y = cells[..., 0], cells[..., 1]
    ahead = (x > 6) & (x < 20) & (np.abs(y) < 2)
    road = (img == CH["road"]) | (img == CH["lane_marking"])
    assert road[ahead].mean() > 0.6, road[ahead].mean()
    observed_ahead = img[ahead] != 0
    assert road[ahead][observed_ahead].mean() > 0.85
    for side in (y > 8, y < -8):
        struct = (img == CH["building"]) | (img == CH["vegetation"])
        assert struct[side & (x > -6) & (x < 26)].mean() > 0.08
    one = project(np.c_[cells.reshape(-1, 2), np.full(cells.shape[0] * cells.shape[1], -1.7)],
                  img.ravel(), spec)
    assert (one.sum(0) == 1).all() and (one.argmax(0) == img).all()


def test_query_equals_brute_force_crop_of_all_points(db):
    spec = BevSpec()
    xyz, cls, zrel = db.points_world()
    for pose in _poses(db):
        pts, c, idx = db.query(*pose, spec, return_index=True)
        exy = world2ego_points_2d(np.asarray(xyz[:, :2], np.float64), *pose)
        ref = np.flatnonzero(spec.in_window(exy))
        assert np.array_equal(idx, ref), pose
        assert np.allclose(pts[:, :2], exy[ref], atol=1e-4) and np.array_equal(pts[:, 2], zrel[ref])
        assert np.array_equal(c, cls[ref])
        assert pts.dtype == np.float32 and c.dtype == np.uint16
    for far in ((5000.0, 5000.0, 0.0), (-3e7, 2e9, 1.0)):
        pts, c = db.query(*far, spec)
        assert pts.shape == (0, 3) and c.shape == (0,) and (db.bev(*far, spec) == 0).all()
    with pytest.raises(Exception, match="finite"):
        db.bev(float("nan"), 0.0, 0.0, spec)


def test_fused_bev_equals_projection_of_all_points(db):
    spec = BevSpec()
    xyz, cls, zrel = db.points_world()
    for pose in _poses(db):
        exy = world2ego_points_2d(np.asarray(xyz[:, :2], np.float64), *pose)
        ref = project_classes(np.c_[exy, zrel], np.asarray(cls), spec)
        assert np.array_equal(db.bev(*pose, spec), ref), pose
    small = BevSpec(resolution=0.5, rows=40, cols=60, ego_row=30, ego_col=30)
    pose = _poses(db)[1]
    exy = world2ego_points_2d(np.asarray(xyz[:, :2], np.float64), *pose)
    assert np.array_equal(db.bev(*pose, small), project_classes(np.c_[exy, zrel], np.asarray(cls), small))
    occ = db.occupancy(*pose, spec)
    assert occ.shape == (2, 128, 128) and (occ.sum(0) <= 1).all() and occ[0].sum() > 1000 and occ[1].sum() > 500


def test_rotating_the_query_rotates_the_bev_within_a_cell(db):
    spec = BevSpec()
    x, y, yaw = db.frame_pose2d(0)
    x, y = x + 3.0, y + 0.5
    base = db.bev(x, y, yaw, spec)
    pad = np.pad(base, 1)
    cells = spec.cell_centres_ego().reshape(-1, 2)
    for theta in np.deg2rad([17.0, 45.0, -90.0, 133.0]):
        rot = db.bev(x, y, yaw + theta, spec)
        c, s = np.cos(theta), np.sin(theta)
        q = np.stack([c * cells[:, 0] - s * cells[:, 1], s * cells[:, 0] + c * cells[:, 1]], 1)  # into base's frame
        rc = spec.ego_xy_to_rowcol(q)
        inside = (rc[:, 0] >= 1) & (rc[:, 0] < spec.rows - 1) & (rc[:, 1] >= 1) & (rc[:, 1] < spec.cols - 1)
        lab = rot.reshape(-1)[inside]
        rr, cc = rc[inside, 0] + 1, rc[inside, 1] + 1
        nb = np.stack([pad[rr + dr, cc + dc] for dr in (-1, 0, 1) for dc in (-1, 0, 1)], 1)
        hit = (nb == lab[:, None]).any(1)
        labelled = lab != 0
        assert labelled.sum() > 2000
        assert hit[labelled].mean() > 0.99, (np.rad2deg(theta), hit[labelled].mean())
        # and the rotated picture holds as much of each class as the original (same cells, turned)
        for ch in (CH["road"], CH["building"], CH["vegetation"]):
            a = (lab == ch).sum()
            b = (pad[rr, cc] == ch).sum()
            assert abs(a - b) <= 0.1 * max(a, b) + 20, (ch, a, b)


def test_a_query_reads_only_nearby_tiles(db):
    spec = BevSpec()
    x, y, yaw = db.frame_pose2d(0)
    lo, hi = db.tile_ranges(x, y, yaw, spec)
    n_touched = int((db._a["tile_pt"][hi] - db._a["tile_pt"][lo]).sum())
    assert n_touched < 0.9 * len(db)  # a tiny map: most of it is in view, but not all
    ts = db.settings.tile_size
    keys = db._a["tile_keys"]
    from kitti_lang.mapdb.keys import XY_BITS
    for a, b in zip(lo, hi):
        k = keys[a:b]
        tx = (k & ((1 << (XY_BITS - db.settings.tile_bits)) - 1)) - db._vk.tile_offset
        ty = (k >> (XY_BITS - db.settings.tile_bits)) - db._vk.tile_offset
        centre = np.stack([(tx + 0.5) * ts, (ty + 0.5) * ts], 1)
        assert (np.hypot(centre[:, 0] - x, centre[:, 1] - y) < spec.reach_m + ts).all()


def test_rebuild_with_same_inputs_is_a_cache_hit(seq, tmp_path):
    p1 = build_db(seq, "gt", db_root=tmp_path)
    meta1 = (p1 / "meta.json").read_text()
    t = time.perf_counter()
    p2 = build_db(seq, "gt", db_root=tmp_path)
    assert p2 == p1 and time.perf_counter() - t < 0.5 and (p2 / "meta.json").read_text() == meta1
    p3 = build_db(seq, "gt", db_root=tmp_path, settings=MapDBSettings(voxel_size=0.3))
    p4 = build_db(seq, "gt", frames=slice(0, 2), db_root=tmp_path)
    assert len({p1, p3, p4}) == 3 and MapDB.open(p4).frames.tolist() == [0, 1]
    assert json.loads((p3 / "meta.json").read_text())["settings"]["voxel_size"] == 0.3
    assert sorted(d.name for d in tmp_path.iterdir()) == sorted([p1.name, p3.name, p4.name])


def test_interrupted_build_leaves_nothing_that_is_read(seq, tmp_path):
    plan = plan_for_sequence(seq, "gt")
    real = plan.loader
    calls = []

    def flaky(f):
        calls.append(f)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real(f)

    plan.loader = flaky
    with pytest.raises(KeyboardInterrupt):
        build_from_plan(plan, db_root=tmp_path, chunk_scans=1, workers=1)
    assert list(tmp_path.iterdir()) == []
    # a half-written folder from a killed process (no meta.json) is refused, and cleaned by the next build
    plan.loader = real
    dead = tmp_path / f".tmp-{plan.seq}-x-999999-abc"
    dead.mkdir()
    (dead / "xyz.npy").write_bytes(b"junk")
    with pytest.raises(DataError, match="no meta.json"):
        MapDB.open(dead)
    p = build_from_plan(plan, db_root=tmp_path)
    assert [d.name for d in tmp_path.iterdir()] == [p.name]


def test_errors_name_the_problem(seq, tmp_path, full_root):
    with pytest.raises(DataError, match="not a map database"):
        MapDB.open(tmp_path)
    with pytest.raises(DataError, match="no SemanticKITTI label files"):
        build_db(seq, "gt", frames=slice(3, 6), db_root=tmp_path)
    p = build_db(seq, "gt", frames=slice(3, 6), db_root=tmp_path, settings=MapDBSettings(unlabelled_frames="include"))
    assert set(np.unique(MapDB.open(p).points_world()[1]).tolist()) == {0}
    with pytest.raises(DataError, match="frames have scans"):
        build_db(seq, "gt", frames=slice(100, 200), db_root=tmp_path)
    with pytest.raises(ValueError, match="min_range"):
        MapDBSettings(min_range=50, max_range=40)
    db = MapDB.open(p)
    with pytest.raises(Exception, match="outside sequence"):
        db.frame_pose2d(99999)
    os.remove(p / "cls.npy")
    with pytest.raises(DataError, match="array missing"):
        MapDB.open(p)
