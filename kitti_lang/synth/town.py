"""Procedural towns (seeded, deterministic), the stand-in for CARLA's Town1/Town2.

The road network is a jittered grid with blocks of varied size; some interior roads are removed (which
turns 4-way junctions into T junctions while keeping every node on a through route), some roads bend
(a smooth sideways bulge with straight ends, so branch directions at junctions stay clean), and one
avenue in each direction has four lanes. Grid corners are bends. The town's drive covers every road at
least once (a greedy walk that takes an undriven road where it can, else the shortest way to one, never
a U-turn), on the right-hand lane, with speed limited by curvature.

The world frame is the velodyne frame of the drive's first pose (as for KITTI sequences): the graph is
moved so the drive starts at the origin heading +x, and the ground (gentle hills) is level there.
"""

from __future__ import annotations

import heapq
import math

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from kitti_lang.errors import KittiLangError
from kitti_lang.frames import se2, se3_to_se2
from kitti_lang.synth.graphbuild import GraphBuilder
from kitti_lang.truth.roadgraph import RoadGraph
from kitti_lang.synth.scenery import SENSOR_HEIGHT, GroundModel


class TownSettings(BaseModel):
    """A town: seed and size from ``sequences.yaml`` (``TownEntry``); the rest are generator knobs."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    seed: int = 1
    size_m: float = Field(default=300.0, gt=50)
    traffic_light_share: float = Field(default=0.5, ge=0, le=1)
    block: tuple[float, float] = (55.0, 120.0)
    jitter: float = 6.0
    remove_share: float = 0.1
    curve_share: float = 0.3
    curve_bulge: tuple[float, float] = (6.0, 14.0)
    lane_width: float = 3.25
    parking_share: float = 0.5
    sidewalk: tuple[float, float] = (2.5, 4.5)
    hills_m: float = 1.5
    speed: float = 8.0
    lateral_accel: float = 2.0
    rate_hz: float = 10.0


def _grid_lines(rng, size, lo, hi):
    xs = [-size / 2]
    while xs[-1] < size / 2 - lo:
        xs.append(xs[-1] + rng.uniform(lo, hi))
    xs[-1] = min(xs[-1], size / 2)
    return np.array(xs)


def _connected(nodes, edges) -> bool:
    adj = {n: [] for n in nodes}
    for a, b in edges:
        adj[a].append(b)
        adj[b].append(a)
    start = next(iter(nodes))
    seen, stack = {start}, [start]
    while stack:
        for m in adj[stack.pop()]:
            if m not in seen:
                seen.add(m)
                stack.append(m)
    return len(seen) == len(nodes)


def town_road_graph(st: TownSettings, meta: dict | None = None) -> RoadGraph:
    """The town's road graph in its own frame (centred on the origin)."""
    rng = np.random.default_rng([st.seed, 1001])
    xs = _grid_lines(rng, st.size_m, *st.block)
    ys = _grid_lines(rng, st.size_m, *st.block)
    nx, ny = len(xs), len(ys)
    pos = {}
    for i in range(nx):
        for j in range(ny):
            jx = 0.0 if i in (0, nx - 1) else rng.uniform(-st.jitter, st.jitter)
            jy = 0.0 if j in (0, ny - 1) else rng.uniform(-st.jitter, st.jitter)
            pos[(i, j)] = np.array([xs[i] + jx, ys[j] + jy])
    edges = [((i, j), (i + 1, j)) for i in range(nx - 1) for j in range(ny)] + \
            [((i, j), (i, j + 1)) for i in range(nx) for j in range(ny - 1)]
    # remove some interior edges: every node keeps degree >= 2 and the town stays connected
    deg = {n: 0 for n in pos}
    for a, b in edges:
        deg[a] += 1
        deg[b] += 1
    order = rng.permutation(len(edges))
    removed = set()
    interior = (nx - 2) * (ny - 2)  # each removal turns two 4-way junctions into T junctions
    target = min(int(round(st.remove_share * len(edges))), max(1, interior // 3))
    for k in order:
        if len(removed) >= target:
            break
        a, b = edges[k]
        if deg[a] <= 3 or deg[b] <= 3:  # keep junctions T or 4-way, never create new bends or dead ends
            continue
        trial = [e for q, e in enumerate(edges) if q not in removed and q != k]
        if not _connected(pos, trial):
            continue
        removed.add(int(k))
        deg[a] -= 1
        deg[b] -= 1
    edges = [e for q, e in enumerate(edges) if q not in removed]
    avenue_i = int(rng.integers(1, max(2, nx - 1)))
    avenue_j = int(rng.integers(1, max(2, ny - 1)))

    gb = GraphBuilder()
    nid = {n: gb.add_node(p) for n, p in sorted(pos.items())}
    for a, b in edges:
        pa, pb = pos[a], pos[b]
        L = float(np.hypot(*(pb - pa)))
        t = np.linspace(0, 1, max(3, int(L / 2.0)))
        P = pa + t[:, None] * (pb - pa)
        horizontal = a[1] == b[1]
        avenue = (horizontal and a[1] == avenue_j) or (not horizontal and a[0] == avenue_i)
        border = (horizontal and a[1] in (0, ny - 1)) or (not horizontal and a[0] in (0, nx - 1))
        if not avenue and not border and L > 50 and rng.random() < st.curve_share:
            d = (pb - pa) / L
            nrm = np.array([-d[1], d[0]])
            bulge = rng.uniform(*st.curve_bulge) * rng.choice([-1.0, 1.0])
            prof = np.sin(np.pi * t) ** 2  # zero slope at both ends: roads leave junctions straight
            P = P + (bulge * prof)[:, None] * nrm
        lanes = 4 if avenue else 2
        park = (bool(rng.random() < st.parking_share), bool(rng.random() < st.parking_share))
        gb.add_road(nid[a], nid[b], P[1:-1], width=lanes * st.lane_width, lanes=lanes, lane_width=st.lane_width,
                    parking=park, sidewalk=float(rng.uniform(*st.sidewalk)), kind="town")
    meta = dict(meta or {})
    meta.update({"kind": "town", "seed": st.seed, "size_m": st.size_m, "grid": [nx, ny], "removed_roads": len(removed)})
    return gb.finish(rng, st.traffic_light_share, meta)


# ---------------------------------------------------------------------------------------------------------
# the drive


def _paths_no_uturn(g: RoadGraph, cur: int, came_by: int | None):
    """Dijkstra from ``cur`` whose first step may not go back along road ``came_by``."""
    dist, prev, heap = {cur: 0.0}, {}, []
    for m, r in g.neighbours(cur):
        if r.id == came_by and g.degree(cur) > 1:
            continue
        if r.length < dist.get(m, math.inf):
            dist[m], prev[m] = r.length, cur
            heapq.heappush(heap, (r.length, m))
    while heap:
        d, n = heapq.heappop(heap)
        if d > dist.get(n, math.inf):
            continue
        for m, r in g.neighbours(n):
            nd = d + r.length
            if m != cur and nd < dist.get(m, math.inf):
                dist[m], prev[m] = nd, n
                heapq.heappush(heap, (nd, m))
    return dist, prev


def coverage_route(g: RoadGraph, start: int, rng: np.random.Generator) -> list[int]:
    """A node path from ``start`` that drives every road at least once, without U-turns."""
    todo = set(g.roads)
    path, cur, came = [start], start, None
    guard = 0
    while todo and guard < 10 * len(g.roads) + 10:
        guard += 1
        cands = [(m, r) for m, r in g.neighbours(cur) if r.id in todo and r.id != came]
        if cands:
            m, r = cands[int(rng.integers(len(cands)))]
            todo.discard(r.id)
            path.append(m)
            cur, came = m, r.id
            continue
        dist, prev = _paths_no_uturn(g, cur, came)
        targets = [n for n in dist if any(r.id in todo for _, r in g.neighbours(n))]
        if not targets:
            break
        tgt = min(targets, key=lambda n: (dist[n], n))
        sub = [tgt]
        while sub[-1] != cur:
            sub.append(prev[sub[-1]])
        sub = sub[::-1]
        for a, b in zip(sub[:-1], sub[1:]):
            r = g.edge_between(a, b)
            todo.discard(r.id)
            came = r.id
        path += sub[1:]
        cur = tgt
    return path


def drive_poses(g: RoadGraph, node_path: list[int], ground: GroundModel, st: TownSettings,
                skip_start: float = 12.0) -> tuple[np.ndarray, np.ndarray]:
    """velo2world poses (N, 4, 4) at ``rate_hz`` along a node path, and the lane-centre polyline driven."""
    P = g.route_polyline(node_path, step=0.5)
    s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))]
    keep = s >= skip_start - 1e-9
    P, s = P[keep], s[keep] - s[keep][0]
    h = np.unwrap(np.arctan2(*np.gradient(P, axis=0).T[::-1]))
    from scipy.ndimage import gaussian_filter1d, minimum_filter1d

    kappa = np.abs(np.gradient(gaussian_filter1d(h, 2.0)) / 0.5)
    v = np.minimum(st.speed, np.sqrt(st.lateral_accel / np.maximum(kappa, 1e-6)))
    v = gaussian_filter1d(minimum_filter1d(v, 41), 8.0).clip(2.0, st.speed)
    dt = 1.0 / st.rate_hz
    ts = np.r_[0.0, np.cumsum(np.diff(s) / ((v[1:] + v[:-1]) / 2))]
    tq = np.arange(0.0, ts[-1], dt)
    sq = np.interp(tq, ts, s)
    x, y = np.interp(sq, s, P[:, 0]), np.interp(sq, s, P[:, 1])
    yaw = np.interp(sq, s, h)
    return poses_on_ground(np.stack([x, y], 1), yaw, ground), P


def poses_on_ground(xy: np.ndarray, yaw: np.ndarray, ground: GroundModel, base: float = 1.4) -> np.ndarray:
    """Sensor poses SENSOR_HEIGHT above the ground, pitched and rolled with its slope over the car's base."""
    f = np.stack([np.cos(yaw), np.sin(yaw)], 1)
    lft = np.stack([-f[:, 1], f[:, 0]], 1)
    zf = ground.height(xy + base * f) - ground.height(xy - base * f)
    zl = ground.height(xy + 0.8 * lft) - ground.height(xy - 0.8 * lft)
    X = np.c_[f * 2 * base, zf]
    Yv = np.c_[lft * 1.6, zl]
    X /= np.linalg.norm(X, axis=1, keepdims=True)
    Z = np.cross(X, Yv)
    Z /= np.linalg.norm(Z, axis=1, keepdims=True)
    Y = np.cross(Z, X)
    T = np.tile(np.eye(4), (len(xy), 1, 1))
    T[:, :3, 0], T[:, :3, 1], T[:, :3, 2] = X, Y, Z
    # the sensor sits SENSOR_HEIGHT along the car's up axis above the ground contact point
    T[:, :3, 3] = np.c_[xy, ground.height(xy)] + SENSOR_HEIGHT * Z
    return T


def make_town(st: TownSettings, name: str) -> tuple[RoadGraph, GroundModel, np.ndarray, np.ndarray]:
    """(graph, ground, velo2world poses, driven polyline), all in the velodyne frame of the first pose."""
    g0 = town_road_graph(st, {"name": name})
    rng = np.random.default_rng([st.seed, 2002])
    junctions = g0.junction_ids() or sorted(g0.nodes)
    start = junctions[int(rng.integers(len(junctions)))]
    route = coverage_route(g0, start, rng)
    # the first pose in the town frame (drive_poses starts SKIP m along the lane polyline)
    P = g0.route_polyline(route, step=0.5)
    s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))]
    i = int(np.searchsorted(s, SKIP))
    d = P[i + 1] - P[i - 1]
    yaw0 = math.atan2(d[1], d[0])
    c, s_ = math.cos(yaw0), math.sin(yaw0)
    x0, y0 = P[i]
    world2start = np.array([[c, s_, -(c * x0 + s_ * y0)], [-s_, c, s_ * x0 - c * y0], [0, 0, 1.0]])
    g, ground, velo2world, poly = _anchored(g0, route, world2start, st, float(s[i]))
    err = np.abs(velo2world[0] - np.eye(4)).max()
    if err > 1e-3:
        # on a curved start the drive's first heading (a one-sided difference where the drive is cut) differs
        # from the central one above (town2-seed31: 0.65 deg): anchor the town on the first drive pose itself
        fix = np.linalg.inv(se2(*se3_to_se2(velo2world[0])))  # world2pose0
        g, ground, velo2world, poly = _anchored(g0, route, fix @ world2start, st, float(s[i]))
        err = np.abs(velo2world[0] - np.eye(4)).max()
    if err > 1e-3:
        raise KittiLangError(f"town seed {st.seed}: the drive does not start at the world origin (max deviation "
                             f"{err:.2e}); try another seed")
    velo2world[0] = np.eye(4)
    return g, ground, velo2world, poly


def _anchored(g0: RoadGraph, route, world2start: np.ndarray, st: TownSettings, skip: float):
    """The graph moved by ``world2start``, its ground, and the drive on it (poses, driven polyline)."""
    g = g0.transformed(world2start)
    g.meta["route"] = [int(n) for n in route]
    g.meta["town_frame_to_world"] = world2start.round(9).tolist()
    ground = GroundModel.hills(g.bounds(margin=120), np.random.default_rng([st.seed, 3003]), amplitude=st.hills_m)
    velo2world, poly = drive_poses(g, route, ground, st, skip_start=skip)
    return g, ground, velo2world, poly


SKIP = 12.0
