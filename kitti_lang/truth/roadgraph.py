"""Ground-truth road graph of a synthetic world (a procedural town or a KITTI digital twin).

The graph is the world's *answer key*: it is used for training labels, route annotations and metrics, and
the replay loop must never read it (the loop only sees scans, poses and the map built from them).

File: ``ROOT/sequences/<seq>/roadgraph.json``, written by :meth:`RoadGraph.save`, read by
:meth:`RoadGraph.load` (:func:`load_road_graph` for a sequence). Coordinates are metres in the world frame of the sequence (the velodyne frame of
frame 0, z up; only x, y are stored). Schema (``"schema": "kitti-lang/roadgraph-1"``)::

    {
      "schema": "kitti-lang/roadgraph-1",
      "traffic": "right",                  # right-hand traffic: lanes right of the u->v direction run u->v
      "meta": {...},                       # kind (twin/town), seq, seed, generator version
      "nodes": [{"id": 0, "x": 1.0, "y": 2.0, "is_junction": true, "traffic_light": false, "kind": "junction"}],
      "roads": [{"id": 0, "u": 0, "v": 1,  # end node ids; the centreline runs from node u to node v
                 "centreline": [[x, y], ...],   # (M, 2) polyline, first point = node u, last = node v
                 "width": 6.5,             # carriageway width (m), kerb to kerb without parking strips
                 "lanes": 2,               # total lanes, half in each direction
                 "lane_width": 3.25,
                 "parking": [false, true], # parking strip (2.2 m) on the [left, right] side of u->v
                 "sidewalk": 3.0,          # sidewalk width (m) beyond kerb/parking, both sides
                 "kind": "trajectory"}]    # trajectory | side | stub | town
    }

Node ``kind``: ``junction`` (3 or more roads; ``is_junction`` true), ``end`` (dead end), ``bend`` (2 roads,
e.g. a corner with no side street). ``traffic_light`` is only true at junctions.

API used by later stages (all in world coordinates, angles in radians, counter-clockwise from +x):

- ``branches(node_id)`` -> list of :class:`Branch` (road id, other node, leaving direction ``angle``).
- ``classify_branches(node_id, heading)`` -> ``{"left"|"straight"|"right": Branch}`` for a vehicle
  arriving with ``heading``; ``branch_waypoint(branch, distance)`` -> lane-centre point on that branch.
- ``nearest_road(xy)`` -> :class:`NearestRoad` arrays (road id, distance, arc position, signed offset).
- ``road_mask(x_grid, y_grid)`` -> bool raster of drivable carriageway.
- ``shortest_path(u, v)`` -> node path; ``route_polyline(node_path)`` -> lane-centre polyline of a drive
  along it with right-hand traffic and rounded junction corners.
- ``junctions_passed(xy)`` -> the junctions a trajectory passes with the turn taken there.
"""

from __future__ import annotations

import heapq
import json
import math
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from kitti_lang.errors import DataError, KittiLangError
from kitti_lang.truth.polyline import point_at_distance, polyline_length, polyline_normals, resample_polyline

SCHEMA = "kitti-lang/roadgraph-1"
FILE_NAME = "roadgraph.json"  # beside the scans: ROOT/sequences/<seq>/roadgraph.json
PARKING_WIDTH = 2.2
JUNCTION_DISC = 1.4  # paved disc at a node, in widest half-widths of its roads
TURN_LABELS = ("left", "straight", "right")


def _wrap(a):
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


@dataclass(frozen=True)
class Node:
    id: int
    x: float
    y: float
    is_junction: bool
    traffic_light: bool = False
    kind: str = "junction"

    @property
    def xy(self) -> np.ndarray:
        return np.array([self.x, self.y])


@dataclass(frozen=True, eq=False)
class Road:
    id: int
    u: int
    v: int
    centreline: np.ndarray  # (M, 2), from node u to node v
    width: float = 6.5
    lanes: int = 2
    lane_width: float = 3.25
    parking: tuple[bool, bool] = (False, False)  # (left, right) of the u->v direction
    sidewalk: float = 3.0
    kind: str = "town"

    @property
    def length(self) -> float:
        return polyline_length(self.centreline)

    def half_width(self, with_parking: bool = False) -> tuple[float, float]:
        """(left, right) half widths of the carriageway, optionally with parking strips."""
        h = self.width / 2
        if not with_parking:
            return h, h
        return h + PARKING_WIDTH * self.parking[0], h + PARKING_WIDTH * self.parking[1]

    def other(self, node_id: int) -> int:
        return self.v if node_id == self.u else self.u

    def oriented(self, from_node: int) -> np.ndarray:
        """Centreline starting at ``from_node``."""
        if from_node == self.u:
            return self.centreline
        if from_node == self.v:
            return self.centreline[::-1]
        raise KittiLangError(f"road {self.id} does not touch node {from_node}")

    @property
    def drive_offset(self) -> float:
        """Distance (m) of the rightmost driving lane's centre from the centreline."""
        per_dir = max(1, self.lanes // 2)
        return (per_dir - 0.5) * self.lane_width if self.lanes > 1 else 0.0

    def as_json(self) -> dict:
        return {"id": self.id, "u": self.u, "v": self.v,
                "centreline": [[round(float(x), 3), round(float(y), 3)] for x, y in self.centreline],
                "width": round(float(self.width), 3), "lanes": int(self.lanes), "lane_width": round(float(self.lane_width), 3),
                "parking": [bool(self.parking[0]), bool(self.parking[1])], "sidewalk": round(float(self.sidewalk), 3),
                "kind": self.kind}


@dataclass(frozen=True)
class Branch:
    """A road leaving a node: ``angle`` is its direction (world, rad) measured ``probe`` metres out."""

    node: int
    road: int
    other: int
    angle: float
    length: float


@dataclass(frozen=True)
class NearestRoad:
    """Per query point: road id (-1 if none), distance to the centreline, arc position along the road
    from its u end, signed lateral offset (+ = left of u->v), and the foot point."""

    road: np.ndarray
    distance: np.ndarray
    s: np.ndarray
    offset: np.ndarray
    foot: np.ndarray


@dataclass(frozen=True)
class JunctionPassage:
    """A junction passed by a trajectory: sample indices while inside it, roads in/out, turn taken."""

    node: int
    index_in: int
    index_out: int
    road_in: int
    road_out: int
    turn: str  # left | straight | right | uturn
    angle: float  # heading change (rad, + = left)


@dataclass
class RoadGraph:
    nodes: dict[int, Node]
    roads: dict[int, Road]
    meta: dict = field(default_factory=dict)

    # ---- construction / io -----------------------------------------------------------------------------
    def __post_init__(self):
        for r in self.roads.values():
            for n in (r.u, r.v):
                if n not in self.nodes:
                    raise KittiLangError(f"road {r.id} refers to missing node {n}")

    def save(self, path: str | Path) -> Path:
        path = Path(path)
        doc = {"schema": SCHEMA, "traffic": "right", "meta": self.meta,
               "nodes": [{"id": n.id, "x": round(float(n.x), 3), "y": round(float(n.y), 3), "is_junction": bool(n.is_junction),
                          "traffic_light": bool(n.traffic_light), "kind": n.kind} for n in sorted(self.nodes.values(), key=lambda n: n.id)],
               "roads": [r.as_json() for r in sorted(self.roads.values(), key=lambda r: r.id)]}
        path.write_text(json.dumps(doc, separators=(",", ":")) + "\n")
        return path

    @classmethod
    def load(cls, path: str | Path) -> "RoadGraph":
        path = Path(path)
        if not path.is_file():
            raise DataError(path, "road graph not found (only synthetic worlds have one)")
        try:
            doc = json.loads(path.read_text())
        except (OSError, json.JSONDecodeError) as e:
            raise DataError(path, f"not a readable road graph JSON ({e})") from None
        if doc.get("schema") != SCHEMA:
            raise DataError(path, f"schema {doc.get('schema')!r}, expected {SCHEMA!r}")
        try:
            nodes = {int(n["id"]): Node(int(n["id"]), float(n["x"]), float(n["y"]), bool(n["is_junction"]),
                                        bool(n.get("traffic_light", False)), str(n.get("kind", "junction"))) for n in doc["nodes"]}
            roads = {}
            for r in doc["roads"]:
                c = np.asarray(r["centreline"], dtype=np.float64).reshape(-1, 2)
                roads[int(r["id"])] = Road(int(r["id"]), int(r["u"]), int(r["v"]), c, float(r["width"]), int(r["lanes"]),
                                           float(r["lane_width"]), tuple(bool(b) for b in r["parking"]), float(r["sidewalk"]),
                                           str(r.get("kind", "town")))
        except (KeyError, TypeError, ValueError) as e:
            raise DataError(path, f"malformed road graph entry ({e.__class__.__name__}: {e})") from None
        return cls(nodes, roads, doc.get("meta", {}))

    def transformed(self, x2y: np.ndarray) -> "RoadGraph":
        """The graph under a planar rigid transform (3x3 SE(2) matrix)."""
        R, t = x2y[:2, :2], x2y[:2, 2]
        nodes = {}
        for n in self.nodes.values():
            p = R @ n.xy + t
            nodes[n.id] = Node(n.id, float(p[0]), float(p[1]), n.is_junction, n.traffic_light, n.kind)
        roads = {r.id: Road(r.id, r.u, r.v, r.centreline @ R.T + t, r.width, r.lanes, r.lane_width, r.parking, r.sidewalk, r.kind)
                 for r in self.roads.values()}
        return RoadGraph(nodes, roads, dict(self.meta))

    # ---- topology ----------------------------------------------------------------------------------------
    @cached_property
    def _incident(self) -> dict[int, list[int]]:
        inc: dict[int, list[int]] = {n: [] for n in self.nodes}
        for r in sorted(self.roads.values(), key=lambda r: r.id):
            inc[r.u].append(r.id)
            if r.v != r.u:
                inc[r.v].append(r.id)
        return inc

    def degree(self, node_id: int) -> int:
        return len(self._incident[node_id])

    def junction_ids(self) -> list[int]:
        return sorted(n.id for n in self.nodes.values() if n.is_junction)

    def roads_at(self, node_id: int) -> list[Road]:
        return [self.roads[i] for i in self._incident[node_id]]

    def edge_between(self, a: int, b: int) -> Road:
        """The (shortest) road joining nodes a and b."""
        cands = [self.roads[i] for i in self._incident.get(a, []) if self.roads[i].other(a) == b]
        if not cands:
            raise KittiLangError(f"no road joins nodes {a} and {b}")
        return min(cands, key=lambda r: r.length)

    def branches(self, node_id: int, probe: float = 10.0) -> list[Branch]:
        """Roads leaving ``node_id``, each with its direction measured ``probe`` m (or the road's length) out."""
        if node_id not in self.nodes:
            raise KittiLangError(f"no node {node_id} in the road graph")
        out = []
        for r in self.roads_at(node_id):
            P = r.oriented(node_id)
            L = polyline_length(P)
            p, _ = point_at_distance(P, min(probe, 0.5 * L))
            v = p - P[0]
            out.append(Branch(node_id, r.id, r.other(node_id), float(math.atan2(v[1], v[0])), L))
        return out

    def classify_branches(self, node_id: int, heading: float, arrived_by: int | None = None,
                          straight_tol: float = math.radians(35)) -> dict[str, Branch]:
        """Which branch of a junction is ``left``, ``straight`` and ``right`` for a vehicle heading ``heading``.

        The road arrived by (``arrived_by``, or the branch pointing most nearly backwards) is excluded.
        Relative angle ``a = wrap(branch.angle - heading)``: |a| < straight_tol is straight, a > 0 left,
        a < 0 right; of several candidates the one nearest 0 / +90 / -90 degrees wins."""
        br = self.branches(node_id)
        if arrived_by is None and br:
            back = min(br, key=lambda b: abs(_wrap(b.angle - heading - math.pi)))
            if abs(_wrap(back.angle - heading - math.pi)) < math.radians(60):
                arrived_by = back.road
        best: dict[str, tuple[float, Branch]] = {}
        for b in br:
            if b.road == arrived_by:
                continue
            a = float(_wrap(b.angle - heading))
            if abs(a) > math.radians(160):
                continue
            if abs(a) < straight_tol:
                lab, score = "straight", abs(a)
            elif a > 0:
                lab, score = "left", abs(a - math.pi / 2)
            else:
                lab, score = "right", abs(a + math.pi / 2)
            if lab not in best or score < best[lab][0]:
                best[lab] = (score, b)
        return {k: v for k, (_, v) in sorted(best.items(), key=lambda kv: TURN_LABELS.index(kv[0]))}

    def branch_waypoint(self, branch: Branch, distance: float = 20.0, lane: str = "right") -> np.ndarray:
        """Point ``distance`` m along ``branch`` from its node on the lane centre a driver leaving by it uses
        (``lane="right"``: right-hand traffic), or on the centreline (``lane="centre"``)."""
        r = self.roads[branch.road]
        P = r.oriented(branch.node)
        p, ang = point_at_distance(P, distance)
        if lane == "centre":
            return p
        off = r.drive_offset
        return p + off * np.array([math.sin(ang), -math.cos(ang)])

    def neighbours(self, node_id: int) -> list[tuple[int, Road]]:
        return [(r.other(node_id), r) for r in self.roads_at(node_id)]

    def shortest_path(self, a: int, b: int) -> list[int]:
        """Node path from a to b minimising road length (Dijkstra)."""
        if a not in self.nodes or b not in self.nodes:
            raise KittiLangError(f"shortest_path: unknown node {a if a not in self.nodes else b}")
        dist, prev, heap = {a: 0.0}, {}, [(0.0, a)]
        while heap:
            d, n = heapq.heappop(heap)
            if n == b:
                break
            if d > dist.get(n, math.inf):
                continue
            for m, r in self.neighbours(n):
                nd = d + r.length
                if nd < dist.get(m, math.inf):
                    dist[m], prev[m] = nd, n
                    heapq.heappush(heap, (nd, m))
        if b not in dist:
            raise KittiLangError(f"no path from node {a} to node {b}")
        path = [b]
        while path[-1] != a:
            path.append(prev[path[-1]])
        return path[::-1]

    # ---- geometry ----------------------------------------------------------------------------------------
    @cached_property
    def _samples(self):
        """Dense centreline samples (0.5 m): xy, road id, arc position, tangent angle; plus a KD-tree."""
        from scipy.spatial import cKDTree

        xs, ids, ss, angs = [], [], [], []
        for r in sorted(self.roads.values(), key=lambda r: r.id):
            P = resample_polyline(r.centreline, 0.5)
            d = np.linalg.norm(np.diff(P, axis=0), axis=1)
            s = np.r_[0.0, np.cumsum(d)]
            t = np.gradient(P, axis=0)
            xs.append(P)
            ids.append(np.full(len(P), r.id))
            ss.append(s)
            angs.append(np.arctan2(t[:, 1], t[:, 0]))
        if not xs:
            raise KittiLangError("road graph has no roads")
        X = np.concatenate(xs)
        return X, np.concatenate(ids), np.concatenate(ss), np.concatenate(angs), cKDTree(X)

    @cached_property
    def _road_half(self) -> dict[int, tuple[float, float, float, float]]:
        return {r.id: (*r.half_width(False), *r.half_width(True)) for r in self.roads.values()}

    def nearest_road(self, xy: np.ndarray, max_distance: float = np.inf) -> NearestRoad:
        """Nearest road centreline to each point of ``xy`` ((2,) or (N, 2))."""
        q = np.atleast_2d(np.asarray(xy, dtype=np.float64))
        X, ids, ss, angs, tree = self._samples
        d, i = tree.query(q, distance_upper_bound=max_distance + 0.5 if np.isfinite(max_distance) else np.inf)
        ok = np.isfinite(d)
        i = np.where(ok, i, 0)
        c, s_ = np.cos(angs[i]), np.sin(angs[i])
        v = q - X[i]
        along = v[:, 0] * c + v[:, 1] * s_
        off = -v[:, 0] * s_ + v[:, 1] * c
        foot = X[i] + along[:, None] * np.stack([c, s_], 1)
        return NearestRoad(np.where(ok, ids[i], -1), np.where(ok, np.abs(off), np.inf), ss[i] + along, off, foot)

    def road_mask(self, x_grid: np.ndarray, y_grid: np.ndarray, with_parking: bool = False,
                  margin: float = 0.0) -> np.ndarray:
        """True where (x, y) lies on a carriageway (optionally including parking strips), grids of any shape.

        Junction areas are covered because every road runs to its node's centre; within
        ``junction_radius(node)`` of a node where roads meet, the area is drivable too (rounded kerbs)."""
        x_grid, y_grid = np.asarray(x_grid, np.float64), np.asarray(y_grid, np.float64)
        q = np.stack([x_grid.ravel(), y_grid.ravel()], 1)
        X, ids, ss, angs, tree = self._samples
        maxw = max(max(h) for h in self._road_half.values())
        d, i = tree.query(q, distance_upper_bound=maxw + margin + 1.0)
        ok = np.isfinite(d)
        i = np.where(ok, i, 0)
        c, s_ = np.cos(angs[i]), np.sin(angs[i])
        v = q - X[i]
        off = -v[:, 0] * s_ + v[:, 1] * c
        rid = ids[i]
        lut_l = np.zeros(max(self.roads) + 1)
        lut_r = np.zeros(max(self.roads) + 1)
        for r, (hl, hr, pl, pr) in self._road_half.items():
            lut_l[r], lut_r[r] = (pl, pr) if with_parking else (hl, hr)
        lim = np.where(off >= 0, lut_l[rid], lut_r[rid]) + margin
        m = ok & (np.abs(off) <= lim) & (d <= lim + 0.5)
        for n in self.nodes.values():
            if self.degree(n.id) >= 2:
                rr = self.junction_radius(n.id) + margin
                m |= (q[:, 0] - n.x) ** 2 + (q[:, 1] - n.y) ** 2 <= rr * rr
        return m.reshape(x_grid.shape)

    def junction_radius(self, node_id: int) -> float:
        """Radius (m) of the paved disc at a node where roads meet (rounded kerbs): 1.4 widest half-widths."""
        return max(self.roads[k].width for k in self._incident[node_id]) / 2 * JUNCTION_DISC

    def bounds(self, margin: float = 0.0) -> tuple[float, float, float, float]:
        X = self._samples[0]
        lo, hi = X.min(0) - margin, X.max(0) + margin
        return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])

    def total_length(self) -> float:
        return float(sum(r.length for r in self.roads.values()))

    # ---- routes ------------------------------------------------------------------------------------------
    def route_polyline(self, node_path: list[int], step: float = 0.5, corner_radius: float = 7.0,
                       lane: str = "right") -> np.ndarray:
        """Lane-centre polyline (M, 2) of a drive along ``node_path`` with right-hand traffic.

        Each road is offset to its rightmost lane for the direction driven; at each intermediate node the
        two legs are trimmed by ``corner_radius`` and joined by a smooth cubic (Hermite) curve."""
        if len(node_path) < 2:
            raise KittiLangError("route_polyline needs a node path of at least two nodes")
        legs = []
        for a, b in zip(node_path[:-1], node_path[1:]):
            r = self.edge_between(a, b)
            P = resample_polyline(r.oriented(a), step)
            if lane == "right":
                P = P - polyline_normals(P) * r.drive_offset
            legs.append(P)
        out = [legs[0]]
        for k in range(1, len(legs)):
            prev, nxt = out[-1], legs[k]
            a_in = self._trim_end(prev, corner_radius)
            b_out = self._trim_start(nxt, corner_radius)
            p0, p1 = a_in[-1], b_out[0]
            t0 = a_in[-1] - a_in[-2]
            t1 = b_out[1] - b_out[0]
            t0 /= max(np.linalg.norm(t0), 1e-9)
            t1 /= max(np.linalg.norm(t1), 1e-9)
            L = np.linalg.norm(p1 - p0)
            n = max(2, int(L / step) + 1)
            u = np.linspace(0, 1, n)[1:-1, None]
            h00, h10, h01, h11 = 2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2, u**3 - u**2
            curve = h00 * p0 + h10 * L * t0 + h01 * p1 + h11 * L * t1
            out[-1] = a_in
            out.append(curve)
            out.append(b_out)
        return resample_polyline(np.concatenate(out), step)

    @staticmethod
    def _trim_end(P: np.ndarray, r: float) -> np.ndarray:
        d = np.linalg.norm(P - P[-1], axis=1)
        keep = np.flatnonzero(d >= r)
        return P[: keep[-1] + 1] if len(keep) >= 2 else P[: max(2, len(P) // 2)]

    @staticmethod
    def _trim_start(P: np.ndarray, r: float) -> np.ndarray:
        d = np.linalg.norm(P - P[0], axis=1)
        keep = np.flatnonzero(d >= r)
        return P[keep[0]:] if len(keep) >= 2 else P[len(P) // 2:]

    def junctions_passed(self, xy: np.ndarray, radius: float | None = None, min_gap: int = 3) -> list[JunctionPassage]:
        """The junctions a trajectory (N, 2) passes, in order, with the turn taken.

        The turn is the label :meth:`classify_branches` gives the branch left by (the road right after the
        junction disc of ``radius`` m, default: the widest road's width there + 2 m), for the heading on the
        way in: the same left/straight/right the waypoint labels use, so a bent road that carries straight on
        beside a true right turn is ``straight``. Only where the branch left by is none of the classified ones
        (two branches on one side, a U-turn) does the heading change between 15 m before and 15 m after the
        disc decide (|change| < 35 deg straight, > 150 deg U-turn)."""
        xy = np.asarray(xy, dtype=np.float64)
        junc = [self.nodes[j] for j in self.junction_ids()]
        if not junc or len(xy) < 2:
            return []
        J = np.array([[n.x, n.y] for n in junc])
        rad = np.array([radius if radius is not None else max(self.roads[k].width for k in self._incident[n.id]) + 2.0 for n in junc])
        from scipy.spatial import cKDTree

        d, k = cKDTree(J).query(xy)
        inside = d <= rad[k]
        s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))]
        near = self.nearest_road(xy)
        out = []
        i = 0
        N = len(xy)
        while i < N:
            if not inside[i]:
                i += 1
                continue
            j = i
            while j + 1 < N and inside[j + 1] and k[j + 1] == k[i]:
                j += 1
            node = junc[k[i]]
            a = int(np.searchsorted(s, s[i] - 15.0))
            b = int(min(N - 1, np.searchsorted(s, s[j] + 15.0)))
            if b > j and a < i:
                h_in = math.atan2(*(xy[i] - xy[a])[::-1])
                h_out = math.atan2(*(xy[b] - xy[j])[::-1])
                ang = float(_wrap(h_out - h_in))
                turn = "straight" if abs(ang) < math.radians(35) else ("uturn" if abs(ang) > math.radians(150) else ("left" if ang > 0 else "right"))
                r_in, r_out = int(near.road[a]), int(near.road[b])
                r_from, r_to = int(near.road[max(i - 1, 0)]), int(near.road[min(j + 1, N - 1)])
                if turn != "uturn" and r_from != r_to:
                    taken = [lab for lab, br in self.classify_branches(node.id, h_in, arrived_by=r_from).items()
                             if br.road == r_to]
                    turn = taken[0] if taken else turn
                if not out or out[-1].node != node.id or i - out[-1].index_out > min_gap:
                    out.append(JunctionPassage(node.id, i, j, r_in, r_out, turn, ang))
            i = j + 1
        return out

    def summary(self) -> dict:
        deg = [self.degree(n) for n in self.nodes]
        return {"nodes": len(self.nodes), "roads": len(self.roads), "junctions": len(self.junction_ids()),
                "junctions_4way": sum(1 for n in self.nodes if self.degree(n) >= 4),
                "junctions_T": sum(1 for n in self.nodes if self.degree(n) == 3),
                "traffic_lights": sum(1 for n in self.nodes.values() if n.traffic_light),
                "dead_ends": sum(1 for d in deg if d == 1), "road_length_m": round(self.total_length(), 1)}


def road_graph_path(root: str | Path, seq: str) -> Path:
    """Where the road graph of synthetic sequence ``seq`` under data root ``root`` lives."""
    return Path(root) / "sequences" / seq / FILE_NAME


def load_road_graph(sequence) -> RoadGraph:
    """The ground-truth road graph of a synthetic sequence (a :class:`~kitti_lang.data.kitti.KittiSequence`, or
    anything with its ``root`` and ``seq``); a :class:`DataError` for real KITTI, which has none."""
    return RoadGraph.load(road_graph_path(sequence.root, sequence.seq))
