"""Replay recordings: the logger protocol, a small .rrd written and verified with the rerun CLI."""

from __future__ import annotations

import subprocess

import numpy as np
import pytest

from kitti_lang.data.labels import BEV_CHANNELS, CHANNEL_COLOURS, CHANNEL_INDEX, SEMANTIC_KITTI_CLASSES
from kitti_lang.frames import ego2world_points_2d
from kitti_lang.planning import advance_along, plan
from kitti_lang.planning import scenarios as S
from kitti_lang.viz import (
    BEV_CLASS_OFFSET, NullLogger, ReplayLogger, RerunLogger, VizError, annotation_classes, verify_recording,
)
from kitti_lang.viz.recording import rerun_cli, voxel_downsample

ENTITIES = ["/world/map", "/world/route/gt", "/world/trajectory", "/world/ego", "/world/ego/car",
            "/world/ego/path", "/world/ego/waypoint", "/bev/semantic", "/bev/path", "/bev/waypoint", "/token",
            "/info", "/metrics/plan_ms"]


def _map_points(bev: np.ndarray):
    """World points for a BEV scene at the origin: one point per cell centre, SemanticKITTI ids."""
    from kitti_lang.bev import BevSpec

    to_class = {CHANNEL_INDEX["road"]: 40, CHANNEL_INDEX["lane_marking"]: 60, CHANNEL_INDEX["building"]: 50,
                CHANNEL_INDEX["vegetation"]: 70, CHANNEL_INDEX["pole"]: 80, CHANNEL_INDEX["unlabelled"]: 48}
    xy = BevSpec().cell_centres_ego().reshape(-1, 2)
    ids = np.array([to_class.get(int(c), 0) for c in bev.ravel()])
    return np.column_stack([xy, np.full(len(xy), -1.73)]), ids


def _replay(logger: ReplayLogger, steps: int = 4) -> list[tuple[float, float, float]]:
    """A tiny closed loop on the straight-road BEV: plan to a waypoint, advance 2 m, repeat."""
    bev = S.straight()
    pts, ids = _map_points(bev)
    logger.log_map(pts, ids)
    logger.log_route(np.column_stack([np.linspace(0, 30, 31), np.zeros(31)]), "gt")
    pose = (0.0, 0.0, 0.0)
    poses = [pose]
    for step in range(steps):
        wp = np.array([18.0, 0.5])
        r = plan(bev, wp)
        logger.log_step(step, pose, bev, wp, r.path, "straight" if step < 2 else None,
                        {"plan_ms": r.ms, "status": r.status, "iterations": r.iterations})
        dx, dy, dyaw = advance_along(r.path, 2.0)
        (wx, wy), = ego2world_points_2d(np.array([[dx, dy]]), *pose)
        pose = (float(wx), float(wy), pose[2] + dyaw)
        poses.append(pose)
        logger.log_trajectory(np.array([p[:2] for p in poses]))
    logger.close()
    return poses


def test_null_logger_is_a_replay_logger_and_does_nothing(tmp_path):
    log = NullLogger()
    assert isinstance(log, ReplayLogger)
    with log:
        poses = _replay(log)
    assert len(poses) == 5 and poses[-1][0] == pytest.approx(8.0, abs=0.1)
    assert list(tmp_path.iterdir()) == []


def test_recording_verifies_and_holds_the_entity_tree(tmp_path):
    out = tmp_path / "rec" / "replay.rrd"
    with RerunLogger(out, app_id="kitti-lang-test", recording_id="test-1") as log:
        assert isinstance(log, ReplayLogger)
        _replay(log)
        log.close()  # closing twice is fine
    assert 10_000 < out.stat().st_size < 5_000_000
    verify_recording(out)
    stats = subprocess.run([rerun_cli(), "rrd", "stats", str(out)], capture_output=True, text=True, timeout=120)
    assert stats.returncode == 0, stats.stderr
    text = stats.stdout
    for entity in ENTITIES + ["/"]:
        assert f"\n{entity}:" in text, f"{entity} missing from the recording"
    assert "\nstep:" in text


def test_annotation_context_covers_both_id_spaces():
    classes = annotation_classes()
    ids = [c[0] for c in classes]
    assert len(ids) == len(set(ids))
    by_id = {c[0]: c for c in classes}
    for cid, (name, rgb) in SEMANTIC_KITTI_CLASSES.items():
        assert by_id[cid][1:] == (name, rgb)
    for i, name in enumerate(BEV_CHANNELS):
        assert by_id[BEV_CLASS_OFFSET + i] == (BEV_CLASS_OFFSET + i, f"bev:{name}", CHANNEL_COLOURS[name])
    assert max(SEMANTIC_KITTI_CLASSES) < BEV_CLASS_OFFSET


def test_map_downsampling_is_deterministic_and_bounded():
    rng = np.random.default_rng(3)
    pts = rng.uniform(0, 20, (20000, 3)).astype(np.float32)
    a = voxel_downsample(pts, 1.0, 5000)
    b = voxel_downsample(pts.copy(), 1.0, 5000)
    np.testing.assert_array_equal(a, b)
    assert len(a) <= 5000 and (np.diff(a) > 0).all()
    few = voxel_downsample(pts, 5.0, 10**6)
    assert len(few) == len(np.unique(np.floor(pts / 5.0), axis=0))


def test_verify_rejects_a_broken_file(tmp_path):
    bad = tmp_path / "broken.rrd"
    bad.write_bytes(b"RRF2 this is not a recording" * 10)
    with pytest.raises(VizError, match="rrd verify' failed"):
        verify_recording(bad)
    with pytest.raises(VizError, match="no such recording"):
        verify_recording(tmp_path / "missing.rrd")


def test_bad_inputs_name_the_problem(tmp_path):
    with RerunLogger(tmp_path / "x.rrd") as log:
        with pytest.raises(VizError, match=r"points_world with shape \(N, 3\)"):
            log.log_map(np.zeros((5, 2)), np.zeros(5))
        with pytest.raises(VizError, match=r"class_ids with shape \(5,\)"):
            log.log_map(np.zeros((5, 3)), np.zeros(4))
        with pytest.raises(VizError, match=r"bev as integer channel indices with shape \(128, 128\)"):
            log.log_step(0, (0, 0, 0), np.zeros((64, 64), np.uint8), np.zeros(2), np.zeros((2, 3)), None)
        with pytest.raises(VizError, match=r"waypoint_ego with shape \(2,\)"):
            log.log_step(0, (0, 0, 0), S.straight(), np.zeros(3), np.zeros((2, 3)), None)
        with pytest.raises(VizError, match="route name"):
            log.log_route(np.zeros((3, 2)), "a/b")
