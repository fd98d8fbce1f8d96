"""Waypoint labels and the judge on hand-made road graphs (real RoadGraph objects, no rendering)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kitti_lang.bev import BevSpec
from kitti_lang.truth.roadgraph import Node, Road, RoadGraph
from kitti_lang.waypoint.metrics import judge, judge_roads
from kitti_lang.language.tokens import TOKENS
from kitti_lang.truth.labels import goal_of, local_roads, resolve_option, scene_of

SPEC = BevSpec()


def _graph(arms: dict[str, float], light: bool, arm_m: float = 60.0) -> RoadGraph:
    """A junction at the origin with arms in the given directions (deg); the ego arrives from 'south' (-y)."""
    nodes = {0: Node(0, 0.0, 0.0, len(arms) >= 3, light and len(arms) >= 3, "junction" if len(arms) >= 3 else "bend")}
    roads = {}
    for k, (name, deg) in enumerate(arms.items(), start=1):
        a = math.radians(deg)
        p = np.array([math.cos(a), math.sin(a)]) * arm_m
        nodes[k] = Node(k, float(p[0]), float(p[1]), False, False, "end")
        roads[k] = Road(k, k, 0, np.linspace(p, [0.0, 0.0], 7), width=6.5, lanes=2, lane_width=3.25)
    return RoadGraph(nodes, roads)


CROSS = {"south": -90, "north": 90, "west": 180, "east": 0}
T_STEM = {"south": -90, "west": 180, "east": 0}  # arriving up the stem: left and right only
T_SIDE = {"south": -90, "north": 90, "east": 0}  # straight and right


def _ego(d_before: float, lateral: float = 0.0):
    """Ego on the right lane of the south arm, heading north, d_before metres before the junction centre."""
    return np.array([1.625 + lateral, -d_before]), math.pi / 2


def test_crossroads_turns_go_to_their_branch_and_n_tokens_straight():
    g = _graph(CROSS, light=False)
    xy, h = _ego(12.0)
    roads = local_roads(g, xy, h)
    assert roads.junction is not None and roads.junction.options == ("left", "straight", "right")
    assert roads.junction.distance_m == pytest.approx(12.0, abs=0.6)
    pose = (xy[0], xy[1], h)
    want = {"L": "left", "R": "right", "NL": "straight", "NR": "straight",
            "TL": "straight", "TR": "straight", "TNL": "straight", "TNR": "straight"}  # no light: T* go straight
    for t in TOKENS:
        assert resolve_option(t, roads) == want[t]
        g_ = goal_of(roads, want[t], pose, SPEC)
        assert g_.decision and g_.label == want[t]
    left = goal_of(roads, "left", pose, SPEC).ego
    right = goal_of(roads, "right", pose, SPEC).ego
    straight = goal_of(roads, "straight", pose, SPEC).ego
    assert left[1] > 5 and right[1] < -5 and abs(straight[1]) < 1.0 and straight[0] > 20
    # right-hand traffic: after a left the car drives west on the north side of the east-west road
    assert left[0] > 12.0 and right[0] < 12.0


def test_signal_tokens_turn_only_at_a_light():
    g = _graph(CROSS, light=True)
    roads = local_roads(g, *_ego(10.0))
    assert resolve_option("TL", roads) == "left" and resolve_option("TR", roads) == "right"
    assert resolve_option("TNL", roads) == "straight"


def test_missing_branch_goes_straight_and_stem_straight_is_undefined():
    roads = local_roads(_graph(T_SIDE, light=False), *_ego(10.0))
    assert roads.junction.options == ("straight", "right")
    assert resolve_option("L", roads) == "straight" and resolve_option("R", roads) == "right"
    stem = local_roads(_graph(T_STEM, light=False), *_ego(10.0))
    assert stem.junction.options == ("left", "right")
    assert resolve_option("L", stem) == "left"
    assert resolve_option("NL", stem) is None and resolve_option("TL", stem) is None  # no straight: undefined
    xy, h = _ego(10.0)
    assert judge(_graph(T_STEM, light=False), (xy[0], xy[1], h), "NR", (20.0, 0.0)) is None


def test_far_junction_is_not_a_decision_and_label_walks_back_into_view():
    g = _graph(CROSS, light=False)
    xy, h = _ego(45.0)  # beyond the horizon (40 m): road ahead
    roads = local_roads(g, xy, h)
    assert roads.junction is None
    gl = goal_of(roads, "ahead", (xy[0], xy[1], h), SPEC)
    assert gl.label == "ahead" and not gl.decision
    assert SPEC.ahead_m - 2.0 < gl.ego[0] < SPEC.ahead_m and abs(gl.ego[1]) < 0.5
    xy, h = _ego(30.0)  # junction ahead but its exits are out of view
    roads = local_roads(g, xy, h)
    assert roads.junction is not None
    gl = goal_of(roads, "left", (xy[0], xy[1], h), SPEC)
    assert not gl.decision and gl.ego[0] < SPEC.ahead_m


def test_judge_accepts_the_branch_and_rejects_others():
    g = _graph(CROSS, light=False)
    xy, h = _ego(10.0)
    pose = (xy[0], xy[1], h)
    roads = local_roads(g, xy, h)
    gt = goal_of(roads, "left", pose, SPEC).ego
    ok = judge_roads(roads, pose, "L", gt + (0.8, -0.6), SPEC)
    assert ok.correct and ok.distance_m == pytest.approx(1.0, abs=1e-6)
    assert not judge_roads(roads, pose, "L", goal_of(roads, "right", pose, SPEC).ego, SPEC).correct
    assert not judge_roads(roads, pose, "L", (6.0, 0.0), SPEC).correct  # stops before the junction
    assert not judge_roads(roads, pose, "NL", gt, SPEC).correct
    # any lane of the branch road counts as on it; off the carriageway does not
    opposite = gt + (-3.25, 0.0)  # the other lane of the west arm (lanes 3.25 m; the west arm runs along x)
    assert judge_roads(roads, pose, "L", opposite, SPEC).correct
    assert not judge_roads(roads, pose, "L", gt + (4.5, 0.0), SPEC).correct  # beyond the kerb
    j = judge(g, pose, "NR", goal_of(roads, "straight", pose, SPEC).ego)
    assert j.correct and j.gt_label == "straight" and j.decision


def test_labels_follow_the_road_not_the_car_under_yaw_perturbation():
    g = _graph(CROSS, light=False)
    xy, h = _ego(8.0)
    roads = local_roads(g, xy, h)
    base = goal_of(roads, "right", (xy[0], xy[1], h), SPEC)
    for d in (-40, -20, 20, 40):
        pose = (xy[0], xy[1], h + math.radians(d))
        gl = goal_of(roads, "right", pose, SPEC)
        if gl.decision:  # in view: the same world point, seen rotated
            assert np.allclose(gl.world, base.world, atol=0.3)
        assert judge_roads(roads, pose, "R", gl.ego, SPEC).correct
        # the unperturbed-ego waypoint is now in the wrong place
        assert not judge_roads(roads, pose, "R", base.ego, SPEC).correct or abs(d) < 30


def test_scene_labels():
    g = _graph(CROSS, light=True)
    xy, h = _ego(9.0)
    s = scene_of(local_roads(g, xy, h), (xy[0], xy[1], h), SPEC)
    assert s.junction and s.left and s.straight and s.right and s.traffic_light
    assert s.distance_m == pytest.approx(9.0, abs=0.01)
    xy, h = _ego(35.0)
    s = scene_of(local_roads(g, xy, h), (xy[0], xy[1], h), SPEC)
    assert not s.junction and s.straight and not s.left
