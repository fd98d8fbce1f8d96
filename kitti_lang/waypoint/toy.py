"""Hand-made worlds for tests and benchmarks: a small grid town as a real :class:`RoadGraph`, rasterised
straight into BEVs (no LiDAR, no map database). Roads 2 x 3.25 m, right-hand traffic, a dashed centre line,
3 m sidewalks (``unlabelled``), buildings or vegetation behind, poles along the kerb, a signal head at each
corner of a junction with a traffic light, a few parked cars.

Only for unit tests and the inference benchmark: the real dataset comes from :mod:`kitti_lang.mapdb`
queries of the synthetic towns (:mod:`kitti_lang.waypoint.dataset`).
"""

from __future__ import annotations

import math

import numpy as np

from kitti_lang.data.labels import CHANNEL_INDEX as CI
from kitti_lang.frames import ego2world_points_2d


def grid_town(nx: int = 4, ny: int = 4, block_m: float = 60.0, drop: float = 0.25, light_share: float = 0.5,
              stub_m: float = 45.0, seed: int = 0):
    """A grid of ``nx`` x ``ny`` nodes ``block_m`` apart; a share ``drop`` of inner roads removed (T-junctions,
    bends); outer nodes get stubs so the border has junctions too. Returns a :class:`RoadGraph`."""
    from kitti_lang.truth.roadgraph import Node, Road, RoadGraph

    rng = np.random.default_rng(seed)
    pos = {(i, j): np.array([i * block_m, j * block_m]) for i in range(nx) for j in range(ny)}
    ids = {k: n for n, k in enumerate(pos)}
    edges = []
    for (i, j) in pos:
        if i + 1 < nx:
            edges.append(((i, j), (i + 1, j)))
        if j + 1 < ny:
            edges.append(((i, j), (i, j + 1)))
    keep = [e for e in edges if rng.random() >= drop]
    extra_nodes: dict[int, np.ndarray] = {}
    nid = len(ids)
    for (i, j), p in pos.items():
        for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            if not (0 <= i + di < nx and 0 <= j + dj < ny) and rng.random() < 0.5:
                extra_nodes[nid] = p + stub_m * np.array([di, dj])
                keep.append(((i, j), nid))
                nid += 1
    xy = {ids[k]: p for k, p in pos.items()} | extra_nodes
    deg: dict[int, int] = {n: 0 for n in xy}
    roads = {}
    for r, (a, b) in enumerate(keep):
        u = ids[a] if isinstance(a, tuple) else a
        v = ids[b] if isinstance(b, tuple) else b
        deg[u] += 1
        deg[v] += 1
        P = np.linspace(xy[u], xy[v], 9)
        roads[r] = Road(r, u, v, P, width=6.5, lanes=2, lane_width=3.25, parking=(False, False), sidewalk=3.0, kind="town")
    nodes = {}
    for n, p in xy.items():
        if deg[n] == 0:
            continue
        junc = deg[n] >= 3
        kind = "junction" if junc else ("bend" if deg[n] == 2 else "end")
        nodes[n] = Node(n, float(p[0]), float(p[1]), junc, bool(junc and rng.random() < light_share), kind)
    return RoadGraph(nodes, roads, {"kind": "toy", "seed": seed})


def lane_poses(graph, step_m: float = 4.0):
    """(road, from_node, s, x, y, heading) along the right lane of every road in both directions."""
    out = []
    for r in graph.roads.values():
        for a in (r.u, r.v):
            P = r.oriented(a)
            v = P[-1] - P[0]
            L = float(np.linalg.norm(v))
            h = math.atan2(v[1], v[0])
            right = np.array([math.sin(h), -math.cos(h)]) * r.drive_offset
            for s in np.arange(1.0, L - 1.0, step_m):
                p = P[0] + v / L * s + right
                out.append((r.id, a, float(s), float(p[0]), float(p[1]), h))
    return out


class ToyRenderer:
    """Rasterises a road graph into the BEV at any pose, like ``MapDB.bev`` would (full visibility)."""

    def __init__(self, graph, spec=None, seed: int = 0, res: float = 0.25):
        from kitti_lang.bev import BevSpec

        self.graph = graph
        self.spec = spec or BevSpec()
        x0, y0, x1, y1 = graph.bounds(margin=40.0)
        self.res = res
        self.origin = np.array([x0, y0])
        W, H = int(math.ceil((x1 - x0) / res)), int(math.ceil((y1 - y0) / res))
        gx, gy = np.meshgrid(x0 + (np.arange(W) + 0.5) * res, y0 + (np.arange(H) + 0.5) * res)
        rng = np.random.default_rng(seed)
        road = graph.road_mask(gx, gy)
        walk = graph.road_mask(gx, gy, margin=3.0) & ~road
        near = graph.nearest_road(np.stack([gx.ravel(), gy.ravel()], 1))
        off = np.abs(near.offset).reshape(gx.shape)
        s = near.s.reshape(gx.shape)
        jdisc = np.zeros(gx.shape, bool)
        for n in graph.nodes.values():
            if n.is_junction:
                jdisc |= (gx - n.x) ** 2 + (gy - n.y) ** 2 <= 9.0 ** 2
        marking = road & (off < 0.2) & ((s % 6.0) < 3.0) & ~jdisc
        world = np.full(gx.shape, CI["building"], np.uint8)
        blocks = (np.floor(gx / 23.0) + 3 * np.floor(gy / 17.0)).astype(int)
        veg_block = rng.random(blocks.max() - blocks.min() + 1) < 0.35
        world[veg_block[blocks - blocks.min()]] = CI["vegetation"]
        world[walk] = CI["unlabelled"]
        world[road] = CI["road"]
        world[marking] = CI["lane_marking"]
        occ = np.where(road | walk, 1, 2).astype(np.uint8)  # free ground, occupied structure
        # poles along the kerb, signal heads at junctions with lights, parked cars
        kerb = walk & (off > 3.7) & (off < 4.1) & ((s % 20.0) < 0.3) & ~jdisc
        world[kerb] = CI["pole"]
        occ[kerb] = 2
        for n in graph.nodes.values():
            if n.traffic_light:
                for sx in (-1, 1):
                    for sy in (-1, 1):
                        c = np.array([n.x + sx * 4.6, n.y + sy * 4.6])
                        m = (gx - c[0]) ** 2 + (gy - c[1]) ** 2 <= 0.45 ** 2
                        world[m] = CI["traffic_light"]
                        occ[m] = 2
        for r in graph.roads.values():
            for _ in range(int(rng.integers(0, 3))):
                t = rng.uniform(0.3, 0.7)
                P = r.centreline
                p = P[0] + t * (P[-1] - P[0])
                d = (P[-1] - P[0]) / max(np.linalg.norm(P[-1] - P[0]), 1e-9)
                nrm = np.array([-d[1], d[0]]) * rng.choice([-1, 1]) * 2.6
                c = p + nrm
                along = (gx - c[0]) * d[0] + (gy - c[1]) * d[1]
                across = -(gx - c[0]) * d[1] + (gy - c[1]) * d[0]
                m = (np.abs(along) <= 2.2) & (np.abs(across) <= 0.9)
                world[m] = CI["vehicle"]
                occ[m] = 2
        self.world, self.occ = world, occ
        self._cells = self.spec.cell_centres_ego().reshape(-1, 2)

    def _lookup(self, img: np.ndarray, x: float, y: float, yaw: float, fill: int) -> np.ndarray:
        w = ego2world_points_2d(self._cells, x, y, yaw)
        ij = np.floor((w - self.origin) / self.res).astype(np.int64)
        H, W = img.shape
        ok = (ij[:, 0] >= 0) & (ij[:, 0] < W) & (ij[:, 1] >= 0) & (ij[:, 1] < H)
        out = np.full(len(w), fill, np.uint8)
        out[ok] = img[ij[ok, 1], ij[ok, 0]]
        return out.reshape(self.spec.shape)

    def bev(self, x: float, y: float, yaw: float, spec=None) -> np.ndarray:
        """(H, W) uint8 channel image, as :meth:`MapDB.bev`."""
        return self._lookup(self.world, x, y, yaw, CI["unlabelled"])

    def occupancy(self, x: float, y: float, yaw: float, spec=None) -> np.ndarray:
        """(2, H, W) uint8 [free, occupied], as :meth:`MapDB.occupancy`."""
        code = self._lookup(self.occ, x, y, yaw, 0)
        return np.stack([code == 1, code == 2]).astype(np.uint8)
