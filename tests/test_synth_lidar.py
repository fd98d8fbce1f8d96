"""The simulated HDL-64E against known geometry, and against the real KITTI scans in ../shared/kitti."""

from __future__ import annotations

import numpy as np
import pytest

from kitti_lang.data.kitti import KittiSequence
from kitti_lang.synth.lidar import LidarSimulator, LidarSpec
from kitti_lang.synth.scenery import _BOX_F, _BOX_V, BUILDING, ROAD, TERRAIN, GroundModel, Mesh, World


def _box_world(wall_x: float = 20.0) -> World:
    """A 200 m square of ground (road where |y| < 4, else terrain) and a wall across x = wall_x."""
    n = 201
    gx, gy = np.meshgrid(np.linspace(-100, 100, n), np.linspace(-100, 100, n))
    V = np.stack([gx.ravel(), gy.ravel(), np.full(gx.size, -1.73)], 1).astype(np.float32)
    i, j = np.meshgrid(np.arange(n - 1), np.arange(n - 1))
    a = (j * n + i).ravel()
    F = np.concatenate([np.stack([a, a + 1, a + n + 1], 1), np.stack([a, a + n + 1, a + n], 1)]).astype(np.uint32)
    wall = (_BOX_V * [1.0, 60.0, 10.0] + [wall_x + 0.5, 0.0, -2.0]).astype(np.float32)
    raster = np.full((1000, 1000), TERRAIN, np.uint8)
    raster[480:520, :] = ROAD  # 0.2 m cells from (-100, -100): |y| < 4 m
    objects = {BUILDING: Mesh(wall, _BOX_F.astype(np.uint32), np.zeros(12, np.uint16))}
    ground = GroundModel(-100, -100, 100.0, np.full((3, 3), -1.73))
    return World(Mesh(V, F), objects, raster, (-100.0, -100.0), 0.2, ground)


@pytest.fixture(scope="module")
def sim():
    return LidarSimulator(_box_world())


def test_beam_geometry_is_hdl64e(sim):
    pts, _ = sim.scan(np.eye(4), 0)
    el = np.degrees(np.arctan2(pts[:, 2], np.hypot(pts[:, 0], pts[:, 1])))
    assert -25.0 < el.min() and el.max() < 2.2
    rings = np.unique(np.round(sim.el, 6))
    assert len(rings) == 64
    spec = LidarSpec()
    assert spec.n_rays == 64 * 2000
    az = np.degrees(np.arctan2(pts[:, 1], pts[:, 0]))
    step = np.median(np.abs(np.diff(az))[np.abs(np.diff(az)) < 1])
    assert step == pytest.approx(0.18, abs=0.01)


def test_ranges_noise_and_labels_match_the_geometry(sim):
    pts, lab = sim.scan(np.eye(4), 1)
    sem = lab & 0xFFFF
    wall = sem == BUILDING
    front = wall & (np.abs(pts[:, 1]) < 2) & (np.abs(pts[:, 2]) < 1)
    assert front.sum() > 50
    assert np.mean(pts[front, 0]) == pytest.approx(20.0, abs=0.01)
    assert np.std(pts[front, 0]) == pytest.approx(LidarSpec().range_noise, rel=0.3)
    g = ~wall
    assert np.all(np.abs(pts[g, 2] + 1.73) < 0.15)
    road = np.abs(pts[:, 1]) < 3.9
    assert np.all(sem[g & road] == ROAD) and np.all(sem[g & (np.abs(pts[:, 1]) > 4.1)] == TERRAIN)
    assert 0 <= pts[:, 3].min() and pts[:, 3].max() < 1


def test_scans_are_deterministic_per_key(sim):
    a = sim.scan(np.eye(4), 7)
    b = sim.scan(np.eye(4), 7)
    c = sim.scan(np.eye(4), 8)
    assert a[0].tobytes() == b[0].tobytes() and a[1].tobytes() == b[1].tobytes()
    assert a[0].tobytes() != c[0].tobytes()


def test_pose_moves_the_scan(sim):
    T = np.eye(4)
    T[0, 3] = 5.0
    pts, lab = sim.scan(T, 0)
    front = ((lab & 0xFFFF) == BUILDING) & (np.abs(pts[:, 1]) < 2) & (np.abs(pts[:, 2]) < 1)
    assert np.mean(pts[front, 0]) == pytest.approx(15.0, abs=0.01)


def test_twin_scan_looks_like_the_real_scan(real_root):
    """Twin of 00 at frame 0 against the real (SemanticKITTI-labelled) scan 0 of 00: point count, height
    and range structure, classes present."""
    from kitti_lang.synth.build import build_twin

    real = KittiSequence(real_root, "00")
    r = real.scan(0)
    rs, _ = real.labels(0)
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        build_twin("00", d, slice(0, 1), workers=1)
        twin = KittiSequence(d, "00")
        s = twin.scan(0)
        ss, _ = twin.labels(0)
    assert len(s) == pytest.approx(len(r), rel=0.1)
    for q in (10, 50, 90):
        assert np.percentile(s[:, 2], q) == pytest.approx(np.percentile(r[:, 2], q), abs=0.5)
    rng_r, rng_s = np.hypot(r[:, 0], r[:, 1]), np.hypot(s[:, 0], s[:, 1])
    assert np.median(rng_s) == pytest.approx(np.median(rng_r), rel=0.35)
    common = {40, 48, 50, 70, 10, 71, 72}
    assert common <= set(np.unique(rs).tolist()) and common <= set(np.unique(ss).tolist())
