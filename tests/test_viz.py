"""Replay recordings: the logger protocol, a small .rrd written and verified with the rerun CLI."""

from __future__ import annotations

import subprocess

import numpy as np
import pytest

from kitti_lang.data.labels import BEV_CHANNELS, CHANNEL_COLOURS, CHANNEL_INDEX, SEMANTIC_KITTI_CLASSES
from kitti_lang.frames import ego2world_points_2d
from kitti_lang.planning import advance_along, plan
from tests.fixtures import planning_scenarios as S
from kitti_lang.viz import (
    BEV_CLASS_OFFSET, NullLogger, ReplayLogger, RerunLogger, VizError, annotation_classes, verify_recording,
)
from kitti_lang.viz.recording import VIEWER_COLOURS, rerun_cli, voxel_downsample

ENTITIES = ["/world/map", "/world/routes/gt/gt", "/world/routes/gt/waypoints",
            "/world/routes/gt/trajectory", "/world/routes/gt/outcome", "/world/routes/later/gt", "/world/ego",
            "/world/ego/car", "/world/ego/path", "/world/ego/waypoint", "/bev/semantic", "/bev/gt", "/bev/path",
            "/bev/waypoint", "/text/route", "/text/pointer", "/text/step", "/events", "/metrics/plan/plan_ms",
            "/metrics/judge/dist_to_route_m", "/metrics/judge/tokens_consumed"]


def _map_points(bev: np.ndarray):
    """World points for a BEV scene at the origin: one point per cell centre, SemanticKITTI ids."""
    from kitti_lang.bev import BevSpec

    to_class = {CHANNEL_INDEX["road"]: 40, CHANNEL_INDEX["lane_marking"]: 60, CHANNEL_INDEX["building"]: 50,
                CHANNEL_INDEX["vegetation"]: 70, CHANNEL_INDEX["pole"]: 80, CHANNEL_INDEX["unlabelled"]: 48}
    xy = BevSpec().cell_centres_ego().reshape(-1, 2)
    ids = np.array([to_class.get(int(c), 0) for c in bev.ravel()])
    return np.column_stack([xy, np.full(len(xy), -1.73)]), ids


def _replay(logger: ReplayLogger, steps: int = 4, failure: str = "wrong turn") -> list[tuple[float, float, float]]:
    """A tiny closed loop on the straight-road BEV: plan to a waypoint, advance 2 m, repeat; the route ends in
    ``failure`` ("" = success). A second route is logged up front and never runs."""
    bev = S.straight()
    pts, ids = _map_points(bev)
    logger.log_map(pts, ids)
    gt = np.column_stack([np.linspace(0, 30, 31), np.zeros(31)])
    logger.log_route(gt, "gt", np.array([[12.0, 0.0], [30.0, 0.0]]))
    logger.log_route(gt + [0.0, 20.0], "later")
    logger.begin_route(1, "gt", "go straight", ["NL", "NR"])
    pose = (0.0, 0.0, 0.0)
    poses = [pose]
    for step in range(1, steps + 1):
        wp = np.array([18.0, 0.5])
        r = plan(bev, wp)
        consumed = 0 if step < 2 else 1 if step < 3 else 2
        logger.log_step(step, pose, bev, wp, r.path, "NL" if step < 3 else None,
                        {"step": step, "route_step": step, "plan_ms": r.ms, "status": r.status,
                         "iterations": r.iterations, "tokens_consumed": consumed, "gt_waypoints_passed": step // 3,
                         "dist_to_route_m": 0.1 * step, "pointer_event": "straight (consumed NL)" if step == 2 else ""})
        dx, dy, dyaw = advance_along(r.path, 2.0)
        (wx, wy), = ego2world_points_2d(np.array([[dx, dy]]), *pose)
        pose = (float(wx), float(wy), pose[2] + dyaw)
        poses.append(pose)
        logger.log_trajectory(np.array([p[:2] for p in poses]))
    logger.end_route(steps, "gt", failure == "", failure, pose)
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
    # the outcome, the failure and the pointer's end state are in the recording as text
    dump = subprocess.run([rerun_cli(), "rrd", "print", "-vvv", str(out)], capture_output=True, text=True, timeout=120)
    assert dump.returncode == 0, dump.stderr
    for needle in ("gt: wrong turn", "failed: wrong turn", "All 2 tokens consumed", "route gt begins",
                   "pointer: straight (consumed NL)", "go straight"):
        assert needle in dump.stdout, f"{needle!r} not in the recording"
    assert "gt: success" not in dump.stdout


def test_series_of_a_metrics_view_have_distinct_colours():
    """Each time series of a view gets its own colour (rerun's hashed defaults made dist_to_route_m and
    gt_waypoints_passed the same red in 'metrics: judge')."""
    from kitti_lang.viz.recording import SERIES_COLOURS, metric_group

    cols = np.array(SERIES_COLOURS, float)
    d = np.linalg.norm(cols[:, None] - cols[None], axis=2)
    assert (d[np.triu_indices(len(cols), 1)] > 60).all()
    from kitti_lang.replay.run import STEP_COLUMNS

    groups: dict[str, int] = {}
    for c in STEP_COLUMNS:
        g = metric_group(c)
        if g is not None:
            groups[g] = groups.get(g, 0) + 1
    assert groups["judge"] == 3 and max(groups.values()) <= len(SERIES_COLOURS), groups


def test_pointer_text_names_the_state_and_the_end():
    from kitti_lang.viz.recording import pointer_text

    assert pointer_text(["L", "NR", "R"], 1, "NR") == ("Tokens: ~~L~~ **[NR]** R\n\nCurrent token **NR** (2 of 3); "
                                                       "1 consumed.")
    end = pointer_text(["L", "R"], 2, "NL")
    assert "All 2 tokens consumed" in end and "`NL`" in end and "**[" not in end
    assert "No tokens" in pointer_text([], 0, "NL")


def test_viewer_colours_tell_the_bev_classes_apart():
    """Pedestrian (255, 30, 30) and traffic light (255, 0, 0) share a red in SemanticKITTI; the viewer's
    AnnotationContext must give every BEV channel (and the overlay colours) a clearly different colour."""
    from kitti_lang.viz.recording import COLOURS

    by_name = {label: np.array(rgb, float) for _, label, rgb in annotation_classes()}
    bev = {n: by_name[f"bev:{n}"] for n in BEV_CHANNELS}
    for a in BEV_CHANNELS:
        for b in BEV_CHANNELS:
            if a < b:
                assert np.linalg.norm(bev[a] - bev[b]) > 70, (a, b, bev[a], bev[b])
    assert np.linalg.norm(by_name["person"] - by_name["traffic-sign"]) > 150
    for key in ("path", "trajectory", "ego"):
        for n in ("road", "pedestrian", "traffic_light"):
            assert np.linalg.norm(np.array(COLOURS[key], float) - bev[n]) > 70, (key, n)


def test_annotation_context_covers_both_id_spaces():
    classes = annotation_classes()
    ids = [c[0] for c in classes]
    assert len(ids) == len(set(ids))
    by_id = {c[0]: c for c in classes}
    for cid, (name, rgb) in SEMANTIC_KITTI_CLASSES.items():
        assert by_id[cid][1:] == (name, VIEWER_COLOURS.get(name, rgb))
    for i, name in enumerate(BEV_CHANNELS):
        assert by_id[BEV_CLASS_OFFSET + i] == (BEV_CLASS_OFFSET + i, f"bev:{name}",
                                               VIEWER_COLOURS.get(name, CHANNEL_COLOURS[name]))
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
