"""Digital twin of a KITTI sequence: a road graph that follows the real ground-truth trajectory.

Recipe (all in the velodyne frame of frame 0, the sequence's world):

1. Resample the trajectory every metre; the road centreline lies half a lane to the *left* of the car
   (right-hand traffic), smoothed over a few metres.
2. Turns (heading change of 55-150 degrees within about 30 m) become corners: the arc is replaced by its two
   straight legs meeting at a corner point, which becomes a node. The real trajectory cuts the corner
   like a real driver; the junction area covers it.
3. Revisits: a stretch that runs within ``merge_radius`` of an earlier stretch, parallel or antiparallel,
   is the same road driven again; only new stretches add roads. Where a new stretch leaves or rejoins a
   known road, that road is split and a junction made.
4. Wherever roads cross (the trajectory crosses itself), a 4-way junction.
5. Every corner gets one or two stubs (a T or a 4-way junction), and straight stretches get seeded side
   streets every ``side_street_spacing`` metres, so "take the second right" has something to count.
6. Traffic lights at a seeded share of the junctions.

**One road network per sequence.** A street profile (sequences.yaml ``streets``, the KITTI-like profiles) changes
the cross-section: lane width, how far right of the centre the car drives (``ego_offset``), parking, sidewalks. It
does not change *where the streets are*: the graph (every junction, side street and stub, and their ids) is derived
with the centreline offset of the clean settings (:func:`reference_offset`), and only then are the trajectory's
roads moved to the profile's offset (:func:`shift_to_offset`). Without that, a 0.4 m different offset moved a few
centreline samples, the seeded side streets drew from a shifted random stream, and the KITTI-like twin of 08 had
other side streets than the clean one (42 junctions instead of 40): the annotated routes, written against the
clean twin's junctions ("take the second right"), were not drivable as written there (08-r03, 08-r04).
"""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np
from pydantic import BaseModel, ConfigDict, Field
from scipy.ndimage import gaussian_filter1d

from kitti_lang.synth.graphbuild import GraphBuilder
from kitti_lang.truth.polyline import nearest_on_polyline, resample_polyline
from kitti_lang.truth.roadgraph import RoadGraph


class TwinSettings(BaseModel):
    """How a twin's road graph is derived from a trajectory (all lengths in metres)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    lane_width: float = 3.25
    merge_radius: float = 6.5
    merge_angle_deg: float = 30.0
    turn_min_deg: float = 55.0
    turn_window: float = 15.0
    side_street_spacing: tuple[float, float] = (55.0, 110.0)
    side_street_length: tuple[float, float] = (40.0, 90.0)
    side_street_clearance: float = 22.0
    stub_clearance: float = 13.0
    four_way_share: float = 0.4
    parking_share: float = 0.45
    sidewalk: tuple[float, float] = (2.5, 4.0)
    traffic_light_share: float = 0.3
    lead_in: float = 70.0
    keep_out: float = Field(default=2.4, description="no scenery closer than this to the real trajectory")
    ego_offset: float | None = Field(
        default=None, description="how far the car drives right of the carriageway centre (m); None: half a lane")

    later_fields: ClassVar[frozenset] = frozenset({"ego_offset"})


def resample_trajectory(xy: np.ndarray, step: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """Trajectory points every ``step`` m (stationary stretches collapse) and the fractional frame index of each."""
    d = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    s = np.r_[0.0, np.cumsum(d)]
    t = np.arange(0.0, s[-1] + 1e-9, step)
    P = np.stack([np.interp(t, s, xy[:, 0]), np.interp(t, s, xy[:, 1])], axis=1)
    return P, np.interp(t, s, np.arange(len(xy), dtype=np.float64))


def _headings(P: np.ndarray) -> np.ndarray:
    g = np.gradient(P, axis=0)
    return np.unwrap(np.arctan2(g[:, 1], g[:, 0]))


def centre_offset(st: TwinSettings) -> float:
    """How far left of the car the road centre lies under ``st`` (m)."""
    return st.lane_width / 2 if st.ego_offset is None else float(st.ego_offset)


def reference_offset() -> float:
    """The centre offset of the clean twin settings: every twin's road network is derived with it."""
    return centre_offset(TwinSettings())


SHIFT_FULL_M = 6.0  # graph points this close to the drive's roads move with them by the whole offset change ...
SHIFT_FADE_M = 20.0  # ... and those farther than this (the far part of a side street) do not move


def shift_to_offset(graph: RoadGraph, Q: np.ndarray, cov: np.ndarray, delta: float) -> RoadGraph:
    """``graph`` with the drive's roads moved ``delta`` metres to their left (negative: right), from the centre
    offset they were derived at to the profile's. ``Q`` (N, 2) is the derived centreline and ``cov`` the samples
    that re-drive an earlier road (only the others made roads, so their heading says which way is left). A point
    moves by ``delta`` along the left normal of its nearest such sample, in full within ``SHIFT_FULL_M`` of it,
    fading to nothing at ``SHIFT_FADE_M`` (side streets bend by a fraction of ``delta`` near their base; their
    far ends stay). Node ids, roads and junctions are unchanged."""
    import dataclasses

    from scipy.spatial import cKDTree

    keep = ~np.asarray(cov, bool)
    if abs(delta) < 1e-9 or not keep.any():
        return graph
    h = _headings(Q)[keep]
    tree = cKDTree(Q[keep])
    normal = np.stack([-np.sin(h), np.cos(h)], axis=1)

    def move(P: np.ndarray) -> np.ndarray:
        P = np.asarray(P, np.float64).reshape(-1, 2)
        d, i = tree.query(P)
        w = np.clip((SHIFT_FADE_M - d) / (SHIFT_FADE_M - SHIFT_FULL_M), 0.0, 1.0)
        return P + (delta * w)[:, None] * normal[i]

    nodes = {}
    for k, n in graph.nodes.items():
        x, y = move(np.array([n.x, n.y]))[0]
        nodes[k] = dataclasses.replace(n, x=float(x), y=float(y))
    roads = {}
    for k, r in graph.roads.items():
        c = move(r.centreline)
        # the ends stay on their (moved) nodes
        c[0] = (nodes[r.u].x, nodes[r.u].y)
        c[-1] = (nodes[r.v].x, nodes[r.v].y)
        roads[k] = dataclasses.replace(r, centreline=c)
    return dataclasses.replace(graph, nodes=nodes, roads=roads)


def centreline_passes(xy: np.ndarray, st: TwinSettings) -> tuple[np.ndarray, list[int]]:
    """The trajectory turned into a road-centre polyline (1 m steps) with turns replaced by corners;
    returns the polyline and the indices of its corner points."""
    P, _ = resample_trajectory(xy, 1.0)
    if len(P) < 10:
        return P, []
    h = _headings(gaussian_filter1d(P, 2.0, axis=0, mode="nearest"))
    n_left = np.stack([-np.sin(h), np.cos(h)], axis=1)
    off = centre_offset(st)
    C = gaussian_filter1d(P + n_left * off, 2.0, axis=0, mode="nearest")
    hc = _headings(C)
    w = int(st.turn_window)
    N = len(C)
    idx = np.arange(N)
    dh = hc[np.minimum(idx + w, N - 1)] - hc[np.maximum(idx - w, 0)]
    cand = np.abs(dh) > math.radians(st.turn_min_deg)
    out, corners = [], []
    last = 0
    i = 0
    while i < N:
        if not cand[i]:
            i += 1
            continue
        j = i
        while j + 1 < N and cand[j + 1] and np.sign(dh[j + 1]) == np.sign(dh[i]):
            j += 1
        apex = i + int(np.argmax(np.abs(dh[i:j + 1])))
        a, b = max(apex - w, last), min(apex + w, N - 1)
        turn = hc[b] - hc[a]
        ok = math.radians(st.turn_min_deg) <= abs(turn) <= math.radians(150) and b - a >= 6
        if ok:
            d0 = np.array([math.cos(hc[a]), math.sin(hc[a])])
            d1 = np.array([math.cos(hc[b]), math.sin(hc[b])])
            den = d0[0] * d1[1] - d0[1] * d1[0]
            if abs(den) > 1e-3:
                q = C[b] - C[a]
                ta = (q[0] * d1[1] - q[1] * d1[0]) / den
                corner = C[a] + ta * d0
                if np.hypot(*(corner - C[apex])) < 15.0 and ta > 0:
                    out.append(C[last:a + 1])
                    leg_in = resample_polyline(np.vstack([C[a], corner]), 1.0)[1:]
                    leg_out = resample_polyline(np.vstack([corner, C[b]]), 1.0)[1:-1]
                    corners.append(sum(len(o) for o in out) + len(leg_in) - 1)
                    out.extend([leg_in, leg_out])
                    last = b
        i = max(j + 1, b + 1 if ok else j + 1)
    out.append(C[last:])
    Q = np.concatenate([o for o in out if len(o)])
    return Q, corners


def _coverage(Q: np.ndarray, st: TwinSettings, min_run: int = 6) -> np.ndarray:
    """covered[i]: Q[i] revisits a road already driven (an earlier sample > 40 m back, close and parallel)."""
    from scipy.spatial import cKDTree

    h = _headings(Q)
    tree = cKDTree(Q)
    pairs = tree.query_ball_point(Q, st.merge_radius)
    cos_tol = math.cos(math.radians(st.merge_angle_deg))
    cov = np.zeros(len(Q), bool)
    for i, js in enumerate(pairs):
        js = np.asarray(js)
        js = js[js < i - 40]
        if len(js):
            c = np.abs(np.cos(h[i] - h[js]))
            cov[i] = bool((c > cos_tol).any())
    # hysteresis: runs shorter than min_run flip to their neighbours' state
    for _ in range(3):
        edges = np.flatnonzero(np.diff(cov.astype(np.int8))) + 1
        starts = np.r_[0, edges]
        ends = np.r_[edges, len(cov)]
        changed = False
        for a, b in zip(starts, ends):
            if b - a < min_run and a > 0 and b < len(cov):
                cov[a:b] = ~cov[a]
                changed = True
        if not changed:
            break
    return cov


def _attach(gb: GraphBuilder, p: np.ndarray, exclude_tail_of: int | None = None, max_d: float = 12.0,
            snap: float = 12.0) -> int | None:
    """A node on the nearest existing road to ``p`` (splitting it), or None if no road is near."""
    best = None
    for k, r in gb.roads.items():
        P = r["pts"]
        if k == exclude_tail_of:
            s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))]
            keep = s < s[-1] - 40.0
            if keep.sum() < 2:
                continue
            P = P[keep]
        f = nearest_on_polyline(P, p)
        d, foot = f.distance, f.point
        if d < max_d and (best is None or d < best[0]):
            best = (d, k, foot)
    if best is None:
        return None
    _, k, foot = best
    n = gb.nearest_node(foot, snap)
    if n is not None:
        if gb.degree(n) and n not in (gb.roads[k]["u"], gb.roads[k]["v"]) and nearest_on_polyline(gb.roads[k]["pts"], gb.nodes[n]).distance < snap:
            gb.split(k, gb.nodes[n], node=n)
        return n
    return gb.split(k, foot, snap=snap)


def twin_road_graph(velo2world: np.ndarray, st: TwinSettings, seed: int, meta: dict) -> RoadGraph:
    """The road graph of a twin from its (N, 4, 4) velodyne poses in the world (velo0) frame: derived at the
    clean settings' centre offset, then moved to ``st``'s (module docs: one road network per sequence)."""
    off, ref = centre_offset(st), reference_offset()
    derive = st if abs(off - ref) < 1e-9 else st.model_copy(update={"ego_offset": ref})
    graph, Q, cov = _derive_graph(velo2world, derive, seed, meta)
    return shift_to_offset(graph, Q, cov, off - ref)


def _derive_graph(velo2world: np.ndarray, st: TwinSettings, seed: int, meta: dict):
    rng = np.random.default_rng([seed, 7001])
    Q, corners = centreline_passes(velo2world[:, :2, 3], st)
    cov = _coverage(Q, st)

    def attrs(kind: str) -> dict:
        sw = float(rng.uniform(*st.sidewalk))
        park = (bool(rng.random() < st.parking_share), bool(rng.random() < st.parking_share))
        return {"width": 2 * st.lane_width, "lanes": 2, "lane_width": st.lane_width, "sidewalk": sw,
                "parking": park, "kind": kind}

    gb = GraphBuilder()
    _trajectory_roads(gb, Q, corners, cov, attrs)
    gb.add_crossings(snap=10.0)
    gb.collapse_short_roads(12.0)
    # the drive's first and last roads go on beyond the recording (no dead end right behind the car)
    for n in sorted(gb.nodes):
        if gb.node_kind.get(n) == "end" and gb.degree(n) == 1:
            gb.extend_end(n, st.lead_in, st.side_street_clearance)
    _corner_stubs(gb, rng, st, attrs)
    _side_streets(gb, rng, st, attrs)
    return gb.finish(rng, st.traffic_light_share, meta), Q, cov


def _trajectory_roads(gb: GraphBuilder, Q: np.ndarray, corners, cov: np.ndarray, attrs) -> None:
    """The roads the drive runs on: each uncovered run of the centreline, split at its corners, attached to the
    road it comes from and rejoined to the one it drives onto next."""
    edges = np.flatnonzero(np.diff(cov.astype(np.int8))) + 1
    starts, ends = np.r_[0, edges], np.r_[edges, len(Q)]
    for a, b in zip(starts, ends):
        if cov[a]:
            continue
        seg = Q[a:b]
        if len(seg) < 2:
            continue
        # start: attach to the road we come from, if any
        u = _attach(gb, seg[0]) if a > 0 else None
        if u is None:
            u = gb.add_node(seg[0], "end")
        # split the run at its corners
        cut = [c - a for c in corners if a < c < b - 1]
        pieces = np.split(np.arange(len(seg)), cut)
        cur = u
        for pi, ix in enumerate(pieces):
            last_piece = pi == len(pieces) - 1
            if last_piece:
                v = gb.add_node(seg[ix[-1]], "end")
            else:
                v = gb.add_node(seg[ix[-1] + 1], "corner")
            inner = seg[ix[1:-1]] if len(ix) > 2 else np.zeros((0, 2))
            k = gb.add_road(cur, v, inner, **attrs("trajectory"))
            cur = v
        # end: rejoin the road we drive onto next (possibly this run's own start)
        if b < len(Q):
            n = _attach(gb, seg[-1], exclude_tail_of=k)
            if n is not None and n != cur:
                gb.merge_node_into(cur, n)


def _corner_stubs(gb: GraphBuilder, rng, st: TwinSettings, attrs) -> None:
    """Stubs at corners: a T (one stub) or a 4-way (two) at every node where two roads meet at an angle
    (trajectory corners and places where runs joined)."""
    for n in sorted(gb.nodes):
        if gb.degree(n) != 2:
            continue
        p = gb.nodes[n]
        dirs = []
        for k in gb.incident(n):
            r = gb.roads[k]
            P = r["pts"] if r["u"] == n else r["pts"][::-1]
            q = P[min(len(P) - 1, 5)]
            dirs.append(math.atan2(*(p - q)[::-1]))  # direction pointing *out of* the node, opposite the road
        if len(dirs) != 2 or abs(math.remainder(dirs[0] - dirs[1], 2 * math.pi)) < math.radians(40):
            continue  # the two roads continue each other: a straight or gently bending road, not a corner
        order = list(rng.permutation(len(dirs)))
        want = 2 if rng.random() < st.four_way_share else 1
        made = 0
        for o in order:
            if made >= want:
                break
            L = float(rng.uniform(*st.side_street_length))
            tip = gb.try_branch(p, dirs[o], L, st.stub_clearance, 25.0, exclude_near=st.stub_clearance)
            if tip is not None:
                e = gb.add_node(tip[-1], "end")
                gb.add_road(n, e, tip[1:-1], **attrs("stub"))
                made += 1



def _side_streets(gb: GraphBuilder, rng, st: TwinSettings, attrs) -> None:
    """Side streets along straight stretches of trajectory roads."""
    for k in sorted(list(gb.roads)):
        if k not in gb.roads or gb.roads[k]["kind"] != "trajectory":
            continue
        P = gb.roads[k]["pts"]
        s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))]
        pos = float(rng.uniform(*st.side_street_spacing)) * 0.6
        bases = []
        while pos < s[-1] - 30.0:
            if pos > 30.0:
                bases.append(pos)
            pos += float(rng.uniform(*st.side_street_spacing))
        rid, consumed = k, 0.0
        for sb in bases:
            if rid not in gb.roads:
                break
            P = gb.roads[rid]["pts"]
            s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))]
            i = int(np.clip(np.searchsorted(s, sb - consumed), 1, len(P) - 2))
            base = P[i]
            tdir = P[min(i + 2, len(P) - 1)] - P[max(i - 2, 0)]
            ang = math.atan2(tdir[1], tdir[0])
            sides = {0: [1], 1: [-1], 2: [1, -1]}[int(rng.choice(3, p=[0.4, 0.4, 0.2]))]
            tips = []
            for sd in sides:
                dev = math.radians(float(rng.uniform(-12, 12)))
                L = float(rng.uniform(*st.side_street_length))
                tip = gb.try_branch(base, ang + sd * math.pi / 2 + dev, L, st.side_street_clearance, 30.0,
                                    exclude_near=st.side_street_clearance, extra_keep=None)
                if tip is not None and gb.nearest_node(base, 30.0) is None:
                    tips.append(tip)
            if not tips:
                continue
            v = gb.roads[rid]["v"]
            n = gb.split(rid, base)
            consumed += float(s[i])
            for tip in tips:
                e = gb.add_node(tip[-1], "end")
                gb.add_road(n, e, tip[1:-1], **attrs("side"))
            # continue along the second half of the split road
            nxt = [q for q in gb.incident(n) if gb.roads[q]["u"] == n and gb.roads[q]["v"] == v]
            rid = nxt[0] if nxt else -1
