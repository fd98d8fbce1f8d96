"""A mutable road-graph builder (nodes, polyline roads, splitting, crossings, side streets), frozen into a
:class:`~kitti_lang.truth.roadgraph.RoadGraph` by :meth:`GraphBuilder.finish`. Used by the town and twin
generators; nothing outside ``synth`` needs it."""

from __future__ import annotations

import math

import numpy as np

from kitti_lang.truth.polyline import nearest_on_polyline, polyline_length, resample_polyline
from kitti_lang.truth.roadgraph import Node, Road, RoadGraph


def _seg_intersections(A0, A1, B0, B1):
    """Vectorised segment intersection: (mask, t along A, point)."""
    r = A1 - A0
    s = B1 - B0
    den = r[:, 0] * s[:, 1] - r[:, 1] * s[:, 0]
    qp = B0 - A0
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (qp[:, 0] * s[:, 1] - qp[:, 1] * s[:, 0]) / den
        u = (qp[:, 0] * r[:, 1] - qp[:, 1] * r[:, 0]) / den
    m = (np.abs(den) > 1e-9) & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1)
    return m, t, A0 + t[:, None] * r


class GraphBuilder:
    def __init__(self, default_attrs: dict | None = None):
        self.nodes: dict[int, np.ndarray] = {}
        self.node_kind: dict[int, str] = {}
        self.roads: dict[int, dict] = {}
        self._next_node = 0
        self._next_road = 0
        self.default_attrs = dict(default_attrs or {})
        # (road, step) -> (the road's pts array, its resampling): roads get new pts arrays, never edited in place,
        # so the held array's identity says whether the resampling is still that of the road
        self._samples: dict[tuple[int, float], tuple[np.ndarray, np.ndarray]] = {}

    # ---- basic edits -------------------------------------------------------------------------------------
    def add_node(self, xy, kind: str = "") -> int:
        i = self._next_node
        self._next_node += 1
        self.nodes[i] = np.asarray(xy, dtype=np.float64).copy()
        self.node_kind[i] = kind
        return i

    def nearest_node(self, xy, radius: float) -> int | None:
        best, bd = None, radius
        for i, p in self.nodes.items():
            d = float(np.hypot(*(p - xy)))
            if d <= bd:
                best, bd = i, d
        return best

    def add_road(self, u: int, v: int, pts, **attrs) -> int:
        P = np.asarray(pts, dtype=np.float64).reshape(-1, 2)
        P = np.vstack([self.nodes[u], P, self.nodes[v]])
        keep = np.r_[True, np.linalg.norm(np.diff(P, axis=0), axis=1) > 1e-6]
        P = P[keep]
        if len(P) < 2:
            P = np.vstack([self.nodes[u], self.nodes[v]])
        i = self._next_road
        self._next_road += 1
        a = dict(self.default_attrs)
        a.update(attrs)
        self.roads[i] = {"u": u, "v": v, "pts": P, **a}
        return i

    def incident(self, node: int) -> list[int]:
        return [k for k, r in self.roads.items() if r["u"] == node or r["v"] == node]

    def degree(self, node: int) -> int:
        return sum((r["u"] == node) + (r["v"] == node) for r in self.roads.values())

    def split(self, road_id: int, xy, snap: float = 0.0, node: int | None = None) -> int:
        """Split a road at the point nearest ``xy``; returns the node there (an end node if within ``snap``)."""
        r = self.roads[road_id]
        P = r["pts"]
        f = nearest_on_polyline(P, np.asarray(xy, dtype=np.float64))
        i, t, foot = f.segment, f.t, f.point
        s_all = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))]
        s_here = s_all[i] + t * (s_all[i + 1] - s_all[i])
        if node is None:
            if s_here <= snap:
                return r["u"]
            if s_all[-1] - s_here <= snap:
                return r["v"]
            node = self.add_node(foot, "junction")
        target = self.nodes[node]
        first = np.vstack([P[: i + 1], target])
        second = np.vstack([target, P[i + 1:]])
        attrs = {k: v for k, v in r.items() if k not in ("u", "v", "pts")}
        del self.roads[road_id]
        if polyline_length(first) > 1e-6 or r["u"] != node:
            self.add_road(r["u"], node, first[1:-1], **attrs)
        if polyline_length(second) > 1e-6 or r["v"] != node:
            self.add_road(node, r["v"], second[1:-1], **attrs)
        return node

    def merge_node_into(self, old: int, new: int) -> None:
        """Move every road end at ``old`` to ``new`` (polylines extended to the new node) and drop ``old``."""
        for k in self.incident(old):
            r = self.roads[k]
            if r["u"] == old:
                r["u"] = new
                r["pts"] = np.vstack([self.nodes[new], r["pts"][1:]]) if np.hypot(*(r["pts"][0] - self.nodes[new])) < 1.0 else np.vstack([self.nodes[new], r["pts"]])
            if r["v"] == old:
                r["v"] = new
                r["pts"] = np.vstack([r["pts"][:-1], self.nodes[new]]) if np.hypot(*(r["pts"][-1] - self.nodes[new])) < 1.0 else np.vstack([r["pts"], self.nodes[new]])
        del self.nodes[old]
        self.node_kind.pop(old, None)

    def move_node(self, n: int, xy) -> None:
        xy = np.asarray(xy, dtype=np.float64)
        self.nodes[n] = xy.copy()
        for k in self.incident(n):
            r = self.roads[k]
            P = r["pts"].copy()
            if r["u"] == n:
                P[0] = xy
            if r["v"] == n:
                P[-1] = xy
            r["pts"] = P

    def collapse_short_roads(self, max_len: float) -> int:
        """Merge the two end nodes of every road shorter than ``max_len`` whose ends are both junction-like
        (degree >= 2) into one node at their midpoint; drops duplicate roads that result."""
        done = 0
        for _ in range(500):
            short = [k for k, r in sorted(self.roads.items())
                     if r["u"] != r["v"] and polyline_length(r["pts"]) < max_len
                     and self.degree(r["u"]) >= 2 and self.degree(r["v"]) >= 2]
            if not short:
                break
            r = self.roads.pop(short[0])
            u, v = r["u"], r["v"]
            self.move_node(u, (self.nodes[u] + self.nodes[v]) / 2)
            self.move_node(v, self.nodes[u])
            self.merge_node_into(v, u)
            done += 1
        self.drop_duplicate_roads()
        for k in [k for k, r in self.roads.items() if r["u"] == r["v"] and polyline_length(r["pts"]) < 3 * max_len]:
            del self.roads[k]
        return done

    def drop_duplicate_roads(self, tol: float = 8.0) -> None:
        from scipy.spatial import cKDTree

        keys = sorted(self.roads)
        for i, a in enumerate(keys):
            if a not in self.roads:
                continue
            for b in keys[i + 1:]:
                if b not in self.roads:
                    continue
                ra, rb = self.roads[a], self.roads[b]
                if {ra["u"], ra["v"]} != {rb["u"], rb["v"]}:
                    continue
                Pa, Pb = resample_polyline(ra["pts"], 1.0), resample_polyline(rb["pts"], 1.0)
                h = max(cKDTree(Pa).query(Pb)[0].max(), cKDTree(Pb).query(Pa)[0].max())
                if h < tol:
                    del self.roads[b if polyline_length(rb["pts"]) >= polyline_length(ra["pts"]) else a]

    # ---- dense samples for clearance queries ---------------------------------------------------------------
    def samples(self, step: float = 2.0, exclude: set[int] | None = None) -> tuple[np.ndarray, np.ndarray]:
        xs, ids = [], []
        for k, r in self.roads.items():
            if exclude and k in exclude:
                continue
            hit = self._samples.get((k, step))
            if hit is not None and hit[0] is r["pts"]:
                P = hit[1]
            else:
                P = resample_polyline(r["pts"], step)
                self._samples[(k, step)] = (r["pts"], P)
            xs.append(P)
            ids.append(np.full(len(P), k))
        if not xs:
            return np.zeros((0, 2)), np.zeros(0, int)
        return np.concatenate(xs), np.concatenate(ids)

    # ---- crossings -------------------------------------------------------------------------------------------
    def add_crossings(self, snap: float = 8.0) -> int:
        """Split roads wherever two of them cross (or one crosses itself); returns the number of new nodes."""
        added = 0
        for _ in range(200):
            hit = self._find_crossing()
            if hit is None:
                break
            ka, kb, p = hit
            n = self.nearest_node(p, snap)
            if n is None:
                n = self.split(ka, p)
                added += 1
            else:
                if n not in (self.roads[ka]["u"], self.roads[ka]["v"]):
                    self.split(ka, self.nodes[n], node=n)
            # road kb may have been re-numbered if ka == kb; find the road that still crosses near p
            cands = [k for k in self.roads if n not in (self.roads[k]["u"], self.roads[k]["v"])
                     and nearest_on_polyline(self.roads[k]["pts"], p).distance < 1.0]
            for k in cands[:1]:
                self.split(k, self.nodes[n], node=n)
        return added

    def _find_crossing(self):
        segs_a, segs_b, rid, sidx = [], [], [], []
        for k, r in sorted(self.roads.items()):
            P = r["pts"]
            segs_a.append(P[:-1])
            segs_b.append(P[1:])
            rid.append(np.full(len(P) - 1, k))
            sidx.append(np.arange(len(P) - 1))
        if not segs_a:
            return None
        A0, A1 = np.concatenate(segs_a), np.concatenate(segs_b)
        rid, sidx = np.concatenate(rid), np.concatenate(sidx)
        from scipy.spatial import cKDTree

        mid = (A0 + A1) / 2
        half = np.linalg.norm(A1 - A0, axis=1).max() / 2 if len(A0) else 0
        pairs = cKDTree(mid).query_pairs(2 * half + 1e-6, output_type="ndarray")
        if len(pairs) == 0:
            return None
        i, j = pairs[:, 0], pairs[:, 1]
        same = rid[i] == rid[j]
        keep = ~same | (np.abs(sidx[i] - sidx[j]) > 2)
        i, j = i[keep], j[keep]
        m, t, p = _seg_intersections(A0[i], A1[i], A0[j], A1[j])
        for q in np.flatnonzero(m):
            a, b, pt = int(rid[i[q]]), int(rid[j[q]]), p[q]
            ra, rb = self.roads[a], self.roads[b]
            shared = {ra["u"], ra["v"]} & {rb["u"], rb["v"]}
            if any(np.hypot(*(self.nodes[s] - pt)) < 3.0 for s in shared):
                continue  # two roads meeting at their common node
            ends = [self.nodes[x] for x in (ra["u"], ra["v"], rb["u"], rb["v"])]
            if a == b and min(np.hypot(*(e - pt)) for e in ends) < 1e-6:
                continue
            return a, b, pt
        return None

    # ---- branches ---------------------------------------------------------------------------------------------
    def try_branch(self, base: np.ndarray, direction: float, length: float, clearance: float, min_length: float,
                   exclude_near: float = 15.0, extra_keep: np.ndarray | None = None, step: float = 2.0) -> np.ndarray | None:
        """A straight street from ``base`` along ``direction`` that keeps ``clearance`` m from every other road
        (ignoring roads within ``exclude_near`` m of the base) and from ``extra_keep`` points; truncated at the
        first conflict, None if shorter than ``min_length``."""
        X, _ = self.samples(step)
        if extra_keep is not None and len(extra_keep):
            X = np.vstack([X, extra_keep])
        X = X[np.hypot(*(X - base).T) > exclude_near] if len(X) else X
        d = np.array([math.cos(direction), math.sin(direction)])
        s = np.arange(step, length + 1e-9, step)
        Q = base + s[:, None] * d
        if len(X):
            from scipy.spatial import cKDTree

            dist, _ = cKDTree(X).query(Q)
            bad = np.flatnonzero((dist < clearance) & (s > exclude_near * 0.5))
            if len(bad):
                s = s[: bad[0]]
                s = s[s <= s.max() - clearance * 0.5] if len(s) else s
        if len(s) == 0 or s[-1] < min_length:
            return None
        return base + np.array([0.0, s[-1]])[:, None] * d

    def extend_end(self, node: int, length: float, clearance: float) -> bool:
        """Prolong the road ending at dead-end ``node`` straight ahead by up to ``length`` m (clearance kept)."""
        inc = self.incident(node)
        if len(inc) != 1:
            return False
        r = self.roads[inc[0]]
        P = r["pts"] if r["u"] == node else r["pts"][::-1]
        q = P[min(len(P) - 1, 4)]
        d = self.nodes[node] - q
        if np.hypot(*d) < 1e-6:
            return False
        ang = math.atan2(d[1], d[0])
        tip = self.try_branch(self.nodes[node], ang, length, clearance, 10.0, exclude_near=clearance)
        if tip is None:
            return False
        ext = resample_polyline(tip, 2.0)[1:]
        P = np.vstack([ext[::-1], P])
        r["pts"] = P if r["u"] == node else P[::-1]
        self.nodes[node] = ext[-1].copy()
        return True

    # ---- freeze ------------------------------------------------------------------------------------------------
    def finish(self, rng: np.random.Generator, traffic_light_share: float, meta: dict, min_road: float = 1.0) -> RoadGraph:
        # drop degenerate roads by merging their end nodes
        for _ in range(100):
            short = [k for k, r in sorted(self.roads.items()) if polyline_length(r["pts"]) < min_road and r["u"] != r["v"]]
            if not short:
                break
            r = self.roads.pop(short[0])
            self.merge_node_into(r["v"], r["u"])
        for k in [k for k, r in self.roads.items() if r["u"] == r["v"]]:
            del self.roads[k]
        used = sorted({r["u"] for r in self.roads.values()} | {r["v"] for r in self.roads.values()})
        remap = {old: new for new, old in enumerate(used)}
        deg = {n: self.degree(n) for n in used}
        junctions = [n for n in used if deg[n] >= 3]
        lights = set()
        for n in junctions:  # one draw per junction in id order: deterministic for a seed
            if rng.random() < traffic_light_share:
                lights.add(n)
        nodes = {}
        for old in used:
            d = deg[old]
            kind = "junction" if d >= 3 else ("end" if d == 1 else "bend")
            p = self.nodes[old]
            nodes[remap[old]] = Node(remap[old], float(p[0]), float(p[1]), d >= 3, old in lights, kind)
        roads = {}
        for new, (k, r) in enumerate(sorted(self.roads.items())):
            attrs = {a: r[a] for a in ("width", "lanes", "lane_width", "sidewalk", "kind") if a in r}
            park = tuple(r.get("parking", (False, False)))
            P = resample_polyline(r["pts"], 2.0) if r.get("resample", True) else r["pts"]
            roads[new] = Road(new, remap[r["u"]], remap[r["v"]], P, parking=park, **attrs)
        return RoadGraph(nodes, roads, meta)
