"""What the road graph says around one pose: the lane the ego drives, the next junction, the route of each
option through it, and from those the ground-truth waypoint of every token and the scene labels.

This is the answer key of the waypoint stage (training labels and metrics). The replay never calls it:
at run time everything the loop knows about the scene comes from the BEV, through the network.

Definitions (all lengths in metres, along the driving lane of right-hand traffic):

- **Lane position**: the road the ego is on and the direction it drives it, found from the pose and the
  *travel heading* (the road direction the car follows; a yaw perturbation rotates the car, not the road).
- **Next junction**: walking forward from the ego through ``bend`` nodes, the first ``is_junction`` node
  within ``horizon_m``. Its options are :meth:`RoadGraph.classify_branches` relative to the arrival heading.
- **Route of an option**: ``RoadGraph.route_polyline`` through the junction into that branch (continued
  through bends), cut at the ego. Its *exit* is where the route reaches the branch lane ``corner_m`` past the
  junction centre; its *entry* the same distance before it.
- **Option of a token** (:func:`resolve_option`): a turn token takes its side when the junction offers it,
  else goes straight; ``N*`` tokens and signal tokens at a junction without a light go straight; going
  straight where there is no straight branch (the stem of a T) is *undefined*: a valid route never asks it,
  and such samples are left out of training and of the metrics. With no junction ahead every token
  follows the road (``ahead``).
- **Ground-truth waypoint** (:func:`goal_of`): on the option's route ``exit_offset_m`` past the exit (or
  ``ahead_m`` along the road when no junction is ahead), walked back along the route until it lies inside the
  BEV (``view_margin_m`` from its border). It is a *branch decision* when the point lies at least
  ``min_exit_m`` onto the branch; otherwise the branch is not in view yet and the point lies on the road
  ahead (label ``ahead``) or inside the junction on the way into the branch (label = the option, not a
  decision). The walk-back makes the label continuous as a junction comes into view.
- **Scene labels** (:func:`scene_of`): the next junction counts as "ahead" while its centre is inside the
  BEV; distance = its ego-frame x (the replay's pointer reads it so); branches offered; traffic light.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from pydantic import BaseModel, ConfigDict, Field

from kitti_lang.errors import KittiLangError
from kitti_lang.frames import ego2world_points_2d, world2ego_points_2d
from kitti_lang.language.tokens import TOKENS, side_of, strip_signal
from kitti_lang.truth.polyline import arc_lengths, distance_to, nearest_on_polyline, point_at

OPTIONS: tuple[str, ...] = ("ahead", "left", "straight", "right")
BRANCHES: tuple[str, ...] = ("left", "straight", "right")
CORNER_M = 7.0  # RoadGraph.route_polyline's default corner radius: where a route leaves / joins a lane
STEP_M = 0.25


class RoadsError(KittiLangError):
    """The road graph cannot answer for this pose (off road, unknown road...)."""


class LabelSettings(BaseModel):
    """How a ground-truth waypoint is read off the road graph (see the module docstring)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    exit_offset_m: float = Field(6.0, gt=0, description="GT waypoint: this far past the junction exit, on the branch")
    ahead_m: float = Field(40.0, gt=0, description="GT waypoint this far along the road when no junction is ahead "
                           "(walked back into view: by default as far as the BEV shows)")
    horizon_m: float = Field(40.0, gt=0, description="look this far along the road for the next junction")
    view_margin_m: float = Field(1.5, ge=0, description="GT waypoints are kept this far inside the BEV border")
    min_exit_m: float = Field(1.0, ge=0, description="a GT point this far onto a branch makes it a branch decision")
    on_branch_tol_m: float = Field(3.5, gt=0, description="judging: a waypoint farther than this from the branch is off it")


# ---- the local road structure ----------------------------------------------------------------------------

@dataclass(frozen=True)
class LanePosition:
    road: int
    from_node: int
    to_node: int
    s: float  # arc along the road's centreline from ``from_node``
    heading: float  # travel direction of the lane there (world, rad)


@dataclass(frozen=True)
class OptionRoute:
    """A drive from the ego through the next junction into one option (world polyline, arcs from the ego)."""

    option: str
    points: np.ndarray  # (M, 2)
    s: np.ndarray  # (M,) arc from the ego's foot point
    s_entry: float  # where the route leaves the approach lane (inf when no junction)
    s_exit: float  # where the route reaches the branch lane (inf when no junction)

    def at(self, s: float) -> np.ndarray:
        return point_at(self.points, self.s, s)

    def part(self, s0: float, s1: float) -> np.ndarray:
        s0, s1 = max(s0, 0.0), min(s1, float(self.s[-1]))
        if s1 <= s0:
            return self.at(s0)[None]
        inner = (self.s > s0) & (self.s < s1)
        return np.vstack([self.at(s0), self.points[inner], self.at(s1)])


@dataclass(frozen=True)
class JunctionAhead:
    node: int
    centre: np.ndarray  # world (2,)
    distance_m: float  # along the lane from the ego to the node centre
    traffic_light: bool
    options: tuple[str, ...]  # subset of BRANCHES, in that order


@dataclass(frozen=True)
class LocalRoads:
    """The road graph around one pose: the lane, the next junction (or None) and a route per option.

    ``carriageways[k]`` lists (centreline (M, 2), half width) of the roads of ``k``: ``'ahead'`` the roads up
    to the junction, an option the roads of its branch."""

    lane: LanePosition
    junction: JunctionAhead | None
    routes: dict[str, OptionRoute] = field(default_factory=dict)  # 'ahead' when no junction, else its options
    carriageways: dict[str, tuple] = field(default_factory=dict)

    def on_carriageway(self, key: str, xy_world: np.ndarray, margin_m: float = 0.5) -> float:
        """How far (m) a world point lies outside the carriageway of ``key``'s roads (<= 0: on it)."""
        q = np.atleast_2d(xy_world)
        return float(min(distance_to(P, q)[0] - hw for P, hw in self.carriageways[key]) - margin_m)

    def approach(self) -> np.ndarray:
        """Lane ahead of the ego up to the junction entry (or the whole road ahead when there is none)."""
        r = next(iter(self.routes.values()))
        return r.part(0.0, r.s_entry if self.junction else float(r.s[-1]))

    def exit_polyline(self, option: str, length: float = 25.0) -> np.ndarray:
        """The option's branch lane from the junction exit on."""
        r = self.routes[option]
        return r.part(r.s_exit, r.s_exit + length)

    def branch_polyline(self, option: str, length: float = 25.0) -> np.ndarray:
        """The option's route from the junction entry (through the junction) to ``length`` past the exit."""
        r = self.routes[option]
        return r.part(r.s_entry, r.s_exit + length)


def locate(graph, xy, heading: float, road: int | None = None) -> LanePosition:
    """The lane of the road graph the ego drives at ``xy`` with travel ``heading``.

    Among roads whose carriageway contains the point (else the nearest), the one best aligned with the
    heading; the direction is the one within 90 degrees of it. ``road`` forces the road."""
    q = np.asarray(xy, dtype=np.float64).reshape(2)
    X, ids, ss, angs, tree = graph._samples
    if road is None:
        idx = tree.query_ball_point(q, r=12.0)
        if not idx:
            near = graph.nearest_road(q)
            if near.road[0] < 0:
                raise RoadsError(f"no road near ({q[0]:.1f}, {q[1]:.1f})")
            idx = [int(tree.query(q)[1])]
        idx = np.asarray(idx)
        d = np.linalg.norm(X[idx] - q, axis=1)
        best = {}
        for i, di in zip(idx, d):
            rid = int(ids[i])
            if rid not in best or di < best[rid][0]:
                best[rid] = (di, i)
        cands = []
        for rid, (di, i) in best.items():
            r = graph.roads[rid]
            inside = di <= 0.5 * r.width + 0.75
            align = abs(math.cos(angs[i] - heading))
            cands.append((not inside, -align if inside else di, rid, i))
        cands.sort()
        _, _, rid, i = cands[0]
    else:
        if road not in graph.roads:
            raise RoadsError(f"road {road} is not in the road graph")
        rid = road
        sel = np.flatnonzero(ids == rid)
        i = int(sel[np.argmin(np.linalg.norm(X[sel] - q, axis=1))])
    r = graph.roads[rid]
    L = r.length
    s_u = float(np.clip(ss[i] + (q - X[i]) @ np.array([math.cos(angs[i]), math.sin(angs[i])]), 0.0, L))
    forward = math.cos(angs[i] - heading) >= 0
    if forward:
        return LanePosition(rid, r.u, r.v, s_u, float(angs[i]))
    return LanePosition(rid, r.v, r.u, L - s_u, float(angs[i] + math.pi))


def _continue_through_bends(graph, node: int, came_by: int, length: float, limit: float) -> list[int]:
    """Nodes after ``node`` (entered by road ``came_by``) following bends until ``limit`` metres."""
    out: list[int] = []
    cur, road = node, came_by
    while length < limit:
        n = graph.nodes[cur]
        if n.is_junction or graph.degree(cur) != 2:
            break
        nxt = [r for r in graph.roads_at(cur) if r.id != road]
        if not nxt:
            break
        road = nxt[0].id
        cur = nxt[0].other(cur)
        out.append(cur)
        length += nxt[0].length
    return out


def _arrival_heading(graph, road_id: int, node: int) -> float:
    P = graph.roads[road_id].oriented(node)[::-1]  # ending at node
    s = arc_lengths(P)
    a = point_at(P, s, max(0.0, s[-1] - 10.0))
    v = P[-1] - a
    return math.atan2(v[1], v[0])


def local_roads(graph, xy, heading: float, settings: LabelSettings | None = None, road: int | None = None) -> LocalRoads:
    """The :class:`LocalRoads` of a pose (``xy`` world, travel ``heading``): see the module docstring."""
    st = settings or LabelSettings()
    q = np.asarray(xy, dtype=np.float64).reshape(2)
    lane = locate(graph, q, heading, road)
    first = graph.roads[lane.road]
    # walk forward to the next junction, through bends
    path = [lane.from_node, lane.to_node]
    roads_in = [lane.road]
    dist = first.length - lane.s
    junction = None
    while True:
        node = graph.nodes[path[-1]]
        if node.is_junction:
            if dist <= st.horizon_m:
                junction = node.id
            break
        if graph.degree(node.id) != 2 or dist > st.horizon_m:
            break
        nxt = [r for r in graph.roads_at(node.id) if r.id != roads_in[-1]]
        if not nxt or nxt[0].other(node.id) in path:
            break
        roads_in.append(nxt[0].id)
        path.append(nxt[0].other(node.id))
        dist += nxt[0].length
    routes: dict[str, OptionRoute] = {}
    cw = {"ahead": tuple(_carriageway(graph, r) for r in roads_in)}
    if junction is None:
        pts = graph.route_polyline(path, step=STEP_M) if len(path) >= 2 else None
        routes["ahead"] = _cut(pts, q, lane, first, math.inf, math.inf, "ahead")
        return LocalRoads(lane, None, routes, cw)
    jn = graph.nodes[junction]
    h_in = _arrival_heading(graph, roads_in[-1], junction)
    branches = graph.classify_branches(junction, h_in, arrived_by=roads_in[-1])
    for opt, br in branches.items():
        tail = [br.other] + _continue_through_bends(graph, br.other, br.road, br.length, 40.0)
        node_path = path + tail
        cw[opt] = (_carriageway(graph, br.road),) + tuple(
            _carriageway(graph, graph.edge_between(a, b).id) for a, b in zip(tail[:-1], tail[1:]))
        try:
            pts = graph.route_polyline(node_path, step=STEP_M)
        except KittiLangError:
            continue
        s_all = arc_lengths(pts)
        entry_pt = _lane_point(graph, roads_in[-1], junction, CORNER_M, arriving=True)
        exit_pt = graph.branch_waypoint(br, min(CORNER_M, 0.6 * br.length))
        s_node = _arc_near(pts, s_all, jn.xy)
        s_entry = nearest_on_polyline(pts, entry_pt, s_all, s_max=s_node).arc
        s_exit = nearest_on_polyline(pts, exit_pt, s_all).arc
        routes[opt] = _cut(pts, q, lane, first, s_entry, s_exit, opt, s_node=s_node)
    if not routes:
        raise RoadsError(f"junction {junction}: no branch could be routed")
    any_route = next(iter(routes.values()))
    d_node = _arc_near_route(any_route, jn.xy)
    j = JunctionAhead(junction, jn.xy.copy(), d_node, bool(jn.traffic_light), tuple(o for o in BRANCHES if o in routes))
    return LocalRoads(lane, j, routes, {k: v for k, v in cw.items() if k == "ahead" or k in routes})


def _carriageway(graph, road_id: int) -> tuple[np.ndarray, float]:
    """(centreline, half width): kerb to kerb including parking strips (the BEV shows them as road)."""
    r = graph.roads[road_id]
    return r.centreline, max(r.half_width(with_parking=True))


def _lane_point(graph, road_id: int, node: int, dist: float, arriving: bool) -> np.ndarray:
    r = graph.roads[road_id]
    P = r.oriented(node)  # starting at node
    s = arc_lengths(P)
    p = point_at(P, s, min(dist, 0.6 * s[-1]))
    v = P[min(1, len(P) - 1)] - P[0]
    ang = math.atan2(v[1], v[0])
    # leaving the node the right lane is to the right; arriving (driving towards the node) it is to the left
    off = r.drive_offset * (1 if arriving else -1)
    return p + off * np.array([-math.sin(ang), math.cos(ang)])


def _arc_near(P: np.ndarray, s: np.ndarray, q: np.ndarray) -> float:
    return float(s[int(np.argmin(np.linalg.norm(P - q, axis=1)))])


def _arc_near_route(route: OptionRoute, q: np.ndarray) -> float:
    return float(route.s[int(np.argmin(np.linalg.norm(route.points - q, axis=1)))])


def _cut(pts: np.ndarray, q: np.ndarray, lane: LanePosition, first_road, s_entry: float, s_exit: float, opt: str,
         s_node: float | None = None) -> OptionRoute:
    """The route from the ego's foot point on (arcs re-based to the ego)."""
    s_all = arc_lengths(pts)
    s_max = s_node if s_node is not None else first_road.length
    s0 = nearest_on_polyline(pts, q, s_all, s_max=s_max).arc
    keep = s_all > s0
    P = np.vstack([point_at(pts, s_all, s0), pts[keep]])
    S = np.r_[0.0, s_all[keep] - s0]
    return OptionRoute(opt, P, S, s_entry - s0, s_exit - s0)


# ---- tokens, goals, scene ----------------------------------------------------------------------------------

def resolve_option(token: str, roads: LocalRoads) -> str | None:
    """The option a token asks for here (see the module docstring); None when undefined."""
    if token not in TOKENS:
        raise KittiLangError(f"unknown behaviour token {token!r}; expected one of {' '.join(TOKENS)}")
    side, straight, signal = side_of(token), strip_signal(token).startswith("N"), token.startswith("T")
    j = roads.junction
    if j is None:
        return "ahead"
    if signal and not j.traffic_light:
        want = "straight"
    elif straight:
        want = "straight"
    else:
        want = side if side in j.options else "straight"
    return want if want in j.options else None


@dataclass(frozen=True)
class Goal:
    option: str  # the option the token resolved to
    label: str  # where the point lies: 'ahead' (approach lane) or the option (its connector or branch)
    decision: bool  # the point lies on the option's branch lane (>= min_exit_m past the exit)
    world: np.ndarray  # (2,)
    ego: np.ndarray  # (2,)
    arc: float  # along the route from the ego


def inside_view(spec, ego_xy: np.ndarray, margin_m: float) -> np.ndarray:
    """bool (...,): ego-frame points at least ``margin_m`` inside the BEV border."""
    x0, x1, y0, y1 = spec.extent()
    e = np.asarray(ego_xy)
    m = margin_m
    return (e[..., 0] >= x0 + m) & (e[..., 0] <= x1 - m) & (e[..., 1] >= y0 + m) & (e[..., 1] <= y1 - m)


def goal_of(roads: LocalRoads, option: str, pose, spec, settings: LabelSettings | None = None) -> Goal:
    """Ground-truth waypoint of ``option`` for the ego at ``pose`` (x, y, yaw): see the module docstring."""
    st = settings or LabelSettings()
    x, y, yaw = pose
    route = roads.routes[option]
    target = route.s_exit + st.exit_offset_m if roads.junction is not None else st.ahead_m
    target = min(target, float(route.s[-1]))
    ss = np.arange(target, -1e-9, -STEP_M)
    pts_w = np.stack([np.interp(ss, route.s, route.points[:, 0]), np.interp(ss, route.s, route.points[:, 1])], 1)
    pts_e = world2ego_points_2d(pts_w, x, y, yaw)
    ok = np.flatnonzero(inside_view(spec, pts_e, st.view_margin_m))
    k = int(ok[0]) if len(ok) else len(ss) - 1
    s_goal = float(ss[k])
    if roads.junction is None or s_goal <= route.s_entry:
        return Goal(option, "ahead", False, pts_w[k], pts_e[k], s_goal)
    return Goal(option, option, s_goal >= route.s_exit + st.min_exit_m, pts_w[k], pts_e[k], s_goal)


@dataclass(frozen=True)
class SceneLabels:
    junction: bool
    distance_m: float  # ego-frame x of the junction centre (0 when none)
    left: bool
    straight: bool
    right: bool
    traffic_light: bool

    def as_array(self) -> np.ndarray:
        return np.array([self.junction, self.distance_m, self.left, self.straight, self.right, self.traffic_light],
                        dtype=np.float32)


def scene_of(roads: LocalRoads, pose, spec) -> SceneLabels:
    """Scene labels of a pose: the next junction while its centre is inside the BEV."""
    x, y, yaw = pose
    j = roads.junction
    if j is not None:
        c = world2ego_points_2d(j.centre[None], x, y, yaw)[0]
        if inside_view(spec, c, 0.0):
            o = set(j.options)
            return SceneLabels(True, float(c[0]), "left" in o, "straight" in o, "right" in o, j.traffic_light)
    return SceneLabels(False, 0.0, False, True, False, False)


def ego_to_world(pose, ego_xy: np.ndarray) -> np.ndarray:
    x, y, yaw = pose
    return ego2world_points_2d(np.atleast_2d(ego_xy), x, y, yaw)
