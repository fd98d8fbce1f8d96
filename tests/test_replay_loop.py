"""The closed loop on a small procedural town with the shipped CNN-D: routes succeed, the same seed gives
the same trajectory, and the token pointer consumes the route's tokens."""

from __future__ import annotations

import numpy as np
import pytest

from kitti_lang.data.kitti import KittiSequence
from kitti_lang.eval.benchmark import route_task
from kitti_lang.eval.routes import town_routes
from kitti_lang.replay.loop import ReplaySettings, pure_pursuit, run_episode
from kitti_lang.sources import SourceInfo


@pytest.fixture(scope="module")
def small_town(small_town_root):
    from kitti_lang.mapdb import MapDB
    from kitti_lang.truth.roadgraph import RoadGraph

    root = small_town_root
    seq = KittiSequence(root, "small")
    db = MapDB.for_sequence(seq, SourceInfo("town", "small", root, "--root"), poses="gt", workers=1)
    graph = RoadGraph.load(root / "sequences" / "small" / "roadgraph.json")
    return db, graph


@pytest.fixture(scope="module")
def wgn():
    from kitti_lang.waypoint import WaypointPredictor

    return WaypointPredictor.load("cnn-d")


def test_routes_succeed_and_replay_is_deterministic(small_town, wgn):
    db, graph = small_town
    routes = town_routes("small", graph, seed=3, counts={1: 4, 2: 2})
    ok = 0
    for route, xy in routes:
        task = route_task(route, xy, list(route.encoding))
        res = run_episode(db, wgn, task, ReplaySettings(seed=5))
        ok += res.success
        if res.success:
            assert res.tokens_consumed == len(route.encoding), res.pointer_events
    assert ok >= len(routes) // 2 + 1, f"the shipped CNN-D drove only {ok} of {len(routes)} small-town routes"
    route, xy = routes[0]
    a = run_episode(db, wgn, route_task(route, xy, list(route.encoding)), ReplaySettings(seed=5))
    b = run_episode(db, wgn, route_task(route, xy, list(route.encoding)), ReplaySettings(seed=5))
    assert np.array_equal(a.trajectory, b.trajectory)


def test_wrong_instruction_is_a_wrong_turn(small_town, wgn):
    db, graph = small_town
    route, xy = town_routes("small", graph, seed=3, counts={1: 1})[0]
    flipped = ["L" if t == "R" else "R" if t == "L" else t for t in route.encoding]
    calls = _CallLog()
    res = run_episode(db, wgn, route_task(route, xy, flipped), ReplaySettings(seed=5), logger=calls, step_offset=100)
    assert not res.success and res.failure in ("wrong turn", "no plan", "stuck")
    # what the logger and steps.csv see: the failure on the step where it happened, global step indices, the
    # judge's distance on the logged step, and the outcome after the last step
    assert [r["failure"] for r in res.records] == [""] * (len(res.records) - 1) + [res.failure]
    assert [r["step"] for r in res.records] == [100 + r["route_step"] for r in res.records]
    assert [r["route_step"] for r in res.records] == list(range(1, res.steps + 1))
    names = [c[0] for c in calls.calls]
    assert names[0] == "begin_route" and names[-1] == "end_route" and names.count("log_step") == res.steps
    assert calls.calls[0][1][:2] == (101, route.id)
    assert calls.calls[-1][1][:4] == (100 + res.steps, route.id, False, res.failure)
    logged = [c[1][6] for c in calls.calls if c[0] == "log_step"]
    assert logged[-1]["failure"] == res.failure and "dist_to_route_m" in logged[-1]
    assert np.allclose(calls.calls[-1][1][4][:2], res.trajectory[-1][:2])


class _CallLog:
    """A replay logger that keeps its calls (name, args)."""

    def __init__(self):
        self.calls = []

    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)
        return lambda *args, **kw: self.calls.append((name, tuple(dict(a) if isinstance(a, dict) else a for a in args)))


def test_pure_pursuit_turns_in_early():
    # an L-shaped plan: 8 m straight, then a right-angle turn to the left
    path = np.array([[x, 0.0, 0.0] for x in np.arange(0, 8, 0.1)] + [[8.0, y, np.pi / 2] for y in np.arange(0, 8, 0.1)])
    dx, dy, dyaw = pure_pursuit(path, 2.0, 10.0)
    assert dy > 0 and dyaw > 0  # already turning towards the corner
    dx, dy, dyaw = pure_pursuit(path, 2.0, 3.0)
    assert abs(dy) < 1e-9 and abs(dyaw) < 1e-9  # look-ahead still on the straight


def test_replay_cli_with_own_instruction_writes_outputs_and_recording(small_town_root, tmp_path, capsys):
    """`kitti-lang replay --instruction ...` on a town under --root: NLE -> WGN -> RRT*, a verified .rrd,
    results that say which data was used."""
    import json

    from kitti_lang.cli import main
    from kitti_lang.truth.roadgraph import RoadGraph

    seq = KittiSequence(small_town_root, "small")
    xy = seq.velo2world("gt")[:, :2, 3]
    graph = RoadGraph.load(small_town_root / "sequences" / "small" / "roadgraph.json")
    p = next(p for p in graph.junctions_passed(xy) if p.turn == "right" and p.index_in > 40)
    prev = [q for q in graph.junctions_passed(xy) if q.index_out < p.index_in]
    start = max(prev[-1].index_out + 8 if prev else 0, p.index_in - 30)
    end = min(len(xy) - 1, p.index_out + 25)
    with pytest.raises(SystemExit) as e:
        main(["replay", "--seq", "small", "--root", str(small_town_root), "--instruction", "Turn right at the next junction.",
              "--start-frame", str(start), "--end-frame", str(end), "--rerun", str(tmp_path / "r.rrd"),
              "--out", str(tmp_path / "out")])
    out = capsys.readouterr()
    assert e.value.code in (0, None), out.err
    assert "procedural town" in out.out and "1/1 routes succeeded" in out.out
    run = (tmp_path / "out" / "latest").resolve()
    summary = json.loads((run / "summary.json").read_text())
    assert summary["data_source"]["kind"] == "town" and summary["results"][0]["tokens"] == "R"
    assert (run / "steps.csv").stat().st_size > 0 and (tmp_path / "r.rrd").stat().st_size > 10_000
    # every column written is documented in the README
    import pandas as pd
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    for name in ("steps.csv", "results.csv"):
        for col in pd.read_csv(run / name).columns:
            assert f"`{col}`" in readme, f"{name} column {col} is not documented in README.md"


def test_choice_ignores_waypoints_collapsed_onto_the_car():
    """At a corner turning left the network's R waypoint (no road to the right) collapses onto the car: it
    must not make the corner look like a junction with a choice on the left."""
    from kitti_lang.replay.loop import _with_choices
    from kitti_lang.replay.pointer import Perception

    seen = Perception(junction=0.9, junction_dist_m=3.6, left=1.0, straight=0.1, right=0.7, light=0.0)
    corner = {"L": np.array([10.8, 13.7]), "NL": np.array([9.0, 13.3]), "R": np.array([0.5, -5.0]),
              "NR": np.array([8.8, 13.0])}
    _, (left, right) = _with_choices(seen, corner)
    assert left > 10  # without the test the collapsed R waypoint shows a "choice"
    _, (left, right) = _with_choices(seen, corner, min_wp_m=8.0)
    assert left < 10 and right == 0.0
    junction = dict(corner, R=np.array([6.0, -12.0]))  # a real branch to the right, near the car inside the junction
    _, (left, right) = _with_choices(seen, junction, min_wp_m=8.0)
    assert left > 10 and right > 10


def test_lane_hold_keeps_the_heading_where_no_road_goes_straight_on():
    """Approaching a T junction from its stem the waypoint for passing (NR) points at a branch: holding toward
    it would steer the car into the left turn before a right one."""
    from types import SimpleNamespace

    from kitti_lang.replay.loop import _approach_goal

    s = ReplaySettings()
    alts = {"NL": np.array([23.0, 6.2]), "NR": np.array([23.1, 6.2])}

    def pred(straight):
        scene = SimpleNamespace(junction_ahead=1.0, junction_dist_m=15.2, left=1.0, straight=straight, right=1.0,
                                traffic_light=0.0)
        return SimpleNamespace(waypoint_ego=np.array([12.4, -10.1]), scene=scene)

    goal, held = _approach_goal(None, None, pred(0.0), "R", s, alts)
    assert held and np.allclose(goal, [15.2 - s.hold_m, 0.0])
    goal, held = _approach_goal(None, None, pred(1.0), "R", s, alts)
    assert held and goal[1] > 1.0  # a road straight on: the lane through the junction, as before


def test_a_left_turn_holds_the_lane_until_the_junction_is_near():
    """12 m before the perceived junction centre of a left turn the car still holds its lane (a goal in its lane,
    toward the lane through the junction), and plans to the waypoint on the branch only nearer: planned from
    there, the turn cut across the oncoming lanes of a wide road (validation town1-seed7-t3-02, KITTI-like
    profile: 8.9 m off the route). With hold_m 10 (before) it planned to the branch already."""
    from types import SimpleNamespace

    from kitti_lang.replay.loop import _approach_goal

    s = ReplaySettings()
    alts = {"NL": np.array([24.0, 0.5]), "NR": np.array([24.0, 0.3])}

    def pred(dist):
        scene = SimpleNamespace(junction_ahead=1.0, junction_dist_m=dist, left=1.0, straight=1.0, right=1.0,
                                traffic_light=0.0)
        return SimpleNamespace(waypoint_ego=np.array([18.0, 13.3]), scene=scene)

    goal, held = _approach_goal(None, None, pred(12.0), "L", s, alts)
    assert held and 4.0 <= goal[0] <= 6.0 and abs(goal[1]) < 0.5
    goal, held = _approach_goal(None, None, pred(9.0), "L", s, alts)
    assert not held and np.allclose(goal, [18.0, 13.3])
