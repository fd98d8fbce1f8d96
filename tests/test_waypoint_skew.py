"""Skewed-junction oversampling (SamplingSettings.skew_share): the arm-skew measure, the sampler and the cache key."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kitti_lang.bev import BevSpec
from kitti_lang.truth.roadgraph import Node, Road, RoadGraph
from kitti_lang.waypoint.dataset import LabelWorld, _lanes, dataset_key, junction_skew_deg, sample_world, skewed_lanes
from kitti_lang.waypoint.settings import LabelSettings, SamplingSettings
from tests.fixtures.toy_town import ToyRenderer, toy_world

SPEC = BevSpec()


def _two_junctions(bend_deg: float) -> RoadGraph:
    """Junction 0 at the origin (arms N, S, W straight; the east arm, road 4, leaves ``bend_deg`` off the
    grid for 16 m and bends back to node 4 at (80, 0)), and a plain crossing 1 at (0, 200) with straight arms."""
    nodes = {0: Node(0, 0.0, 0.0, True, False, "junction"), 1: Node(1, 0.0, 200.0, True, False, "junction")}
    roads = {}
    ends = {2: (0.0, -80.0), 3: (-80.0, 0.0), 5: (0.0, 280.0), 6: (-80.0, 200.0), 7: (80.0, 200.0)}
    for n, (x, y) in ends.items():
        nodes[n] = Node(n, x, y, False, False, "end")
    for rid, (n, j) in enumerate([(2, 0), (3, 0), (5, 1), (6, 1), (7, 1)], start=10):
        roads[rid] = Road(rid, n, j, np.linspace(ends[n], (nodes[j].x, nodes[j].y), 9), width=6.5, lanes=2,
                          lane_width=3.25)
    roads[20] = Road(20, 0, 1, np.linspace((0.0, 0.0), (0.0, 200.0), 21), width=6.5, lanes=2, lane_width=3.25)
    nodes[4] = Node(4, 80.0, 0.0, False, False, "end")
    a = math.radians(bend_deg)
    kink = np.array([math.cos(a), math.sin(a)]) * 20.0
    P = np.vstack([np.linspace((0.0, 0.0), kink, 6), np.linspace(kink, (80.0, 0.0), 12)[1:]])
    roads[4] = Road(4, 0, 4, P, width=6.5, lanes=2, lane_width=3.25)
    return RoadGraph(nodes, roads)


def _world(g: RoadGraph, name: str) -> LabelWorld:
    r = ToyRenderer(g, seed=0)
    return LabelWorld(name, g, r.bev, r.occupancy, {"kind": "toy"}, name)


def test_skew_is_the_worst_arm_off_its_chord():
    g = _two_junctions(25.0)
    assert junction_skew_deg(g, 1) == pytest.approx(0.0, abs=1e-6)
    s0 = junction_skew_deg(g, 0)
    assert 18.0 < s0 < 30.0  # the bent east arm: ~25 deg minus the chord's own small tilt
    assert junction_skew_deg(g, 2) == 0.0  # a dead end is no junction
    assert junction_skew_deg(_two_junctions(0.0), 0) == pytest.approx(0.0, abs=1e-6)
    lanes, _ = _lanes(g)
    mask = skewed_lanes(g, lanes, 15.0)
    # the lanes driven towards junction 0: from 2, 3, 4 and from junction 1 along road 20
    assert {lanes[i] for i in np.flatnonzero(mask)} == {(10, 2), (11, 3), (4, 4), (20, 1)}
    assert not skewed_lanes(g, lanes, 40.0).any()


def test_skew_share_draws_near_poses_before_the_skewed_junction():
    g = _two_junctions(25.0)
    w = _world(g, "skewtoy")
    st = SamplingSettings(poses=60, junction_share=0.8)
    plain = sample_world(w, 60, st, LabelSettings(), SPEC, seed=1)
    skew = sample_world(w, 60, st.model_copy(update={"skew_share": 1.0}), LabelSettings(), SPEC, seed=1)
    assert skew.meta["skew"] == {"lanes": 4, "poses": 48}
    assert plain.meta["skew"] is None
    jn0 = np.array([np.hypot(x, y) < 40.0 for x, y, _ in skew.pose])
    jn0_plain = np.array([np.hypot(x, y) < 40.0 for x, y, _ in plain.pose])
    # 48 of 60 poses are drawn within 28 m before junction 0; plain sampling spreads them over both junctions
    assert jn0.sum() >= 48 and jn0.sum() > jn0_plain.sum() + 10
    # ... and driving towards it (the lane heading points at the junction centre)
    towards = np.array([np.cos(h) * -x + np.sin(h) * -y > 0 for (x, y, _), h in zip(skew.pose, skew.heading)])
    assert (jn0 & towards).sum() >= 48


def test_inert_skew_settings_keep_the_old_cache_key():
    g = _two_junctions(25.0)
    w = _world(g, "skewtoy")
    flat = toy_world(seed=7, nx=3, ny=3, block_m=55.0)  # a straight grid: no skewed junction
    st = SamplingSettings(poses=10)
    on = st.model_copy(update={"skew_share": 0.5})
    key = lambda world, s: dataset_key(world, 10, s, LabelSettings(), SPEC, 0, None, True)
    assert key(w, st) == key(w, st.model_copy(update={"skew_min_deg": 30.0}))  # share 0: nothing changes
    assert key(w, on) != key(w, st)
    assert key(flat, on) == key(flat, st)  # no skewed lane in the world: same data, same key
