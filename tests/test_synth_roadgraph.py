"""Road graph: JSON round trip, branch geometry, turn classification, routes on the road, trajectories' junctions."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from kitti_lang.errors import DataError
from kitti_lang.truth.polyline import point_at_distance
from kitti_lang.truth.roadgraph import RoadGraph
from kitti_lang.synth.town import TownSettings, coverage_route, make_town, town_road_graph


@pytest.fixture(scope="module")
def town():
    g, ground, velo2world, poly = make_town(TownSettings(seed=5, size_m=200), "t5")
    return g, ground, velo2world, poly


def test_json_round_trip_is_exact(town, tmp_path):
    g = town[0]
    p = g.save(tmp_path / "roadgraph.json")
    h = RoadGraph.load(p)
    assert h.summary() == g.summary()
    assert set(h.nodes) == set(g.nodes) and set(h.roads) == set(g.roads)
    for k, r in g.roads.items():
        assert (h.roads[k].u, h.roads[k].v, h.roads[k].lanes, h.roads[k].parking) == (r.u, r.v, r.lanes, r.parking)
        assert np.abs(h.roads[k].centreline - r.centreline).max() < 1e-3
    # saving the loaded graph gives the same bytes
    assert h.save(tmp_path / "again.json").read_bytes() == p.read_bytes()
    doc = json.loads(p.read_text())
    assert doc["schema"] == "kitti-lang/roadgraph-1" and doc["traffic"] == "right"


def test_load_errors_name_the_file(tmp_path):
    with pytest.raises(DataError, match="road graph not found"):
        RoadGraph.load(tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"schema": "something-else"}))
    with pytest.raises(DataError, match="schema"):
        RoadGraph.load(bad)


def test_town_has_4way_and_T_junctions_and_no_dead_ends():
    g = town_road_graph(TownSettings(seed=1, size_m=320))
    s = g.summary()
    assert s["junctions_4way"] >= 1 and s["junctions_T"] >= 4 and s["dead_ends"] == 0
    assert 0 < s["traffic_lights"] < s["junctions"]
    assert all(g.nodes[n].traffic_light is False for n in g.nodes if not g.nodes[n].is_junction)
    # some roads bend
    straightness = [r.length / np.hypot(*(r.centreline[-1] - r.centreline[0])) for r in g.roads.values()]
    assert max(straightness) > 1.01


def test_roads_end_at_their_nodes_and_branch_angles_follow_the_centrelines(town):
    g = town[0]
    for r in g.roads.values():
        assert np.hypot(*(r.centreline[0] - g.nodes[r.u].xy)) < 1e-6
        assert np.hypot(*(r.centreline[-1] - g.nodes[r.v].xy)) < 1e-6
    for n in g.junction_ids():
        br = g.branches(n)
        assert len(br) == g.degree(n) >= 3
        for b in br:
            p, _ = point_at_distance(g.roads[b.road].oriented(n), 10.0)
            d = p - g.nodes[n].xy
            assert abs(math.remainder(math.atan2(d[1], d[0]) - b.angle, 2 * math.pi)) < 1e-6


def test_classify_branches_left_is_left(town):
    g = town[0]
    n4 = [n for n in g.junction_ids() if g.degree(n) == 4]
    assert n4, "test town should have a 4-way junction"
    n = n4[0]
    for arrive in g.branches(n):
        heading = arrive.angle + math.pi  # driving into the node along this road
        cls = g.classify_branches(n, heading, arrived_by=arrive.road)
        assert set(cls) == {"left", "straight", "right"}
        rel = {k: math.remainder(b.angle - heading, 2 * math.pi) for k, b in cls.items()}
        assert rel["left"] > 0.5 and rel["right"] < -0.5 and abs(rel["straight"]) < 0.6
        # a waypoint on the right lane of the left branch lies to the left of the arriving car
        w = g.branch_waypoint(cls["left"], 20.0) - g.nodes[n].xy
        assert -math.sin(heading) * w[0] + math.cos(heading) * w[1] > 5.0


def test_route_polyline_drives_on_the_right_lane(town):
    g = town[0]
    a, b = g.junction_ids()[0], g.junction_ids()[-1]
    path = g.shortest_path(a, b)
    assert path[0] == a and path[-1] == b and len(path) >= 2
    P = g.route_polyline(path)
    assert g.road_mask(P[:, 0], P[:, 1]).mean() > 0.99
    # away from junctions the polyline sits drive_offset to the right of the centreline
    near = g.nearest_road(P)
    r0 = g.roads[int(near.road[len(P) // 2])]
    away = np.array([min(np.hypot(*(p - g.nodes[j].xy)) for j in g.nodes) > 15 for p in P])
    assert np.median(np.abs(near.offset[away])) == pytest.approx(r0.drive_offset, abs=0.2)


def test_junctions_passed_recovers_the_route(town):
    g, _, velo2world, _ = town
    route = g.meta["route"]
    xy = velo2world[:, :2, 3]
    passed = g.junctions_passed(xy)
    seq = [p.node for p in passed]
    expected = [n for n in route[1:] if g.nodes[n].is_junction]
    # the drive starts 12 m after the first node and covers the whole route
    assert seq[: len(expected) - 1] == expected[: len(seq)][: len(expected) - 1]
    assert {p.turn for p in passed} >= {"left", "right"}
    for p in passed:
        if p.turn in ("left", "right", "straight"):
            assert p.road_in != p.road_out


def test_coverage_route_drives_every_road_without_uturns():
    g = town_road_graph(TownSettings(seed=3, size_m=200))
    route = coverage_route(g, g.junction_ids()[0], np.random.default_rng(0))
    driven = {g.edge_between(a, b).id for a, b in zip(route[:-1], route[1:])}
    assert driven == set(g.roads)
    assert all(route[i] != route[i + 2] for i in range(len(route) - 2))


def _bent_junction():
    """A junction at the origin: the approach from -x, a left (+90 deg), a true right (-93 deg) and a road that
    carries straight on but bends right (-24 deg 10 m out, -45 deg after)."""
    from kitti_lang.synth.graphbuild import GraphBuilder

    b = GraphBuilder({"width": 7.0, "lanes": 2, "lane_width": 3.25})
    j = b.add_node((0.0, 0.0))
    ends = [b.add_node(p) for p in ((-80.0, 0.0), (0.0, 80.0), (-4.0, -80.0), (60.0, -54.0))]
    b.add_road(ends[0], j, [])
    b.add_road(j, ends[1], [])
    b.add_road(j, ends[2], [])
    bent = [(5.0, -1.6), (10.0, -4.5), (15.0, -9.0), (20.0, -14.0), (35.0, -29.0)]
    b.add_road(j, ends[3], bent)
    g = b.finish(np.random.default_rng(0), 0.0, {"name": "bent"})
    return g, bent


def test_a_bent_road_straight_on_is_straight_beside_a_true_right():
    g, bent = _bent_junction()
    # drive along the approach and onto the bent road (right-hand lane ignored: the centreline is enough here)
    P = np.vstack([np.c_[np.linspace(-60, 0, 121), np.zeros(121)], bent, (60.0, -54.0)])
    s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))]
    q = np.arange(0.0, s[-1], 0.5)
    xy = np.c_[np.interp(q, s, P[:, 0]), np.interp(q, s, P[:, 1])]
    (p,) = [p for p in g.junctions_passed(xy) if g.degree(p.node) >= 3]
    assert math.degrees(p.angle) < -35.0  # the old heading-change rule would have called it a right turn
    assert p.turn == "straight"
    j = p.node
    labels = {lab: br.road for lab, br in g.classify_branches(j, 0.0).items()}
    assert p.road_out == labels["straight"] and "right" in labels
