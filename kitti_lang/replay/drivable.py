"""Is an annotated route drivable as written?

A route is replayed from its start frame with only its tokens to go by. It can succeed only if every decision
the drive makes between the start and the destination is named by a token, in order. :func:`check_route`
verifies that against the twin's road graph and the ground-truth trajectory (answer key only, as for the
annotations themselves):

- **waypoints**: each token waypoint names a junction that the drive passes inside the route, after the
  previous token's junction, and the manoeuvre there agrees with the token (L / TL: a left turn; R / TR: a right
  turn; NL / NR / TNL / TNR: straight on);
- **junction passages**: every junction the drive passes (:meth:`RoadGraph.junctions_passed`) that carries no
  token is passed straight on, and does not offer the side of the token still to come (a junction offering a
  right before the junction of ``R`` would be taken for it; for ``TR`` only junctions with a signal count,
  as in the generator);
- **heading changes**: every turn of the drive (the heading changes by more than ``turn_deg`` between
  ``window_m`` before and after a point, measured on the route only) that passes within ``junction_m`` of a
  junction the drive does not pass through its disc lies at a token's junction. This catches turns at junctions that the car cut by more than the junction disc, which
  ``junctions_passed`` therefore does not list (00-r04: a 125 degree right 11 m from node 15). A turn with no
  junction near is a bend: the road offers no choice, and the pointer consumes no token there.

Each problem is one line naming the route, the frames and what is missing. ``kitti-lang annotate`` drops the
routes with problems; ``kitti-lang annotate --check`` runs the check over committed files.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from kitti_lang.language.tokens import branch_asked, side_of

TURN_DEG = 45.0  # the replay pointer's turn_deg: a heading change above it is executed as a turn
WINDOW_M = 15.0  # heading before / after a point, as RoadGraph.junctions_passed measures a passage's turn
COVER_M = 15.0  # a turn peaking within this arc length of a turn token's junction passage is that token's
JUNCTION_M = 15.0  # a turn passing a junction node this close is a turn at that junction (else a bend)


@dataclass(frozen=True)
class Problem:
    route: str
    frames: tuple[int, int]
    what: str

    def __str__(self) -> str:
        return f"{self.route} frames {self.frames[0]}-{self.frames[1]}: {self.what}"


def _wrap(a):
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def _arc(xy: np.ndarray) -> np.ndarray:
    return np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))]


def heading_turns(xy: np.ndarray, turn_deg: float = TURN_DEG,
                  window_m: float = WINDOW_M) -> list[tuple[int, int, int, float]]:
    """Stretches of the drive ``xy`` (N, 2) where the heading changes by more than ``turn_deg`` between
    ``window_m`` before and after a point (windows clipped at the ends): ``(first, last, peak, change_deg)``,
    indices into ``xy``, ``peak`` where the change is largest, and that signed change (+ = left)."""
    xy = np.asarray(xy, dtype=np.float64)
    s = _arc(xy)
    if len(xy) < 3 or s[-1] < 2.0:
        return []
    t = np.arange(0.0, s[-1] + 1e-9, 1.0)
    P = np.stack([np.interp(t, s, xy[:, 0]), np.interp(t, s, xy[:, 1])], axis=1)
    d = np.diff(P, axis=0)
    h = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))  # heading of each 1 m step
    n = len(h)
    w = max(1, int(round(window_m)))
    ch = np.empty(n)
    for k in range(n):
        a, b = max(0, k - w), min(n - 1, k + w)
        ch[k] = h[b] - h[a]
    hot = np.abs(ch) > math.radians(turn_deg)
    out = []
    k = 0
    while k < n:
        if not hot[k]:
            k += 1
            continue
        j = k
        while j + 1 < n and hot[j + 1]:
            j += 1
        peak = k + int(np.argmax(np.abs(ch[k:j + 1])))
        f0 = int(np.searchsorted(s, t[k]))
        f1 = int(min(len(xy) - 1, np.searchsorted(s, t[min(j + 1, len(t) - 1)])))
        fp = int(min(len(xy) - 1, np.searchsorted(s, t[peak])))
        out.append((f0, f1, fp, float(math.degrees(ch[peak]))))
        k = j + 1
    return out


def check_route(route, xy: np.ndarray, graph, turn_deg: float = TURN_DEG, window_m: float = WINDOW_M,
                cover_m: float = COVER_M, junction_m: float = JUNCTION_M) -> list[Problem]:
    """Problems that make ``route`` (an annotations ``Route``) undrivable as written, on the drive ``xy``
    (N, 2; one row per frame of the sequence) through ``graph`` (the twin's road graph). Empty if drivable."""
    xy = np.asarray(xy, dtype=np.float64)
    a, b = route.start_frame, route.end_frame
    if b >= len(xy):
        return [Problem(route.id, (a, b), f"end_frame {b} is past the drive's last frame {len(xy) - 1}")]
    seg = xy[a:b + 1]
    c = _Check(route, xy, _arc(xy), graph, [p for p in graph.junctions_passed(seg)],
               [w for w in route.waypoints if w.token is not None])
    matched = c.match_tokens()
    c.untokened_passages(matched)
    c.unnamed_turns(matched, seg, turn_deg, window_m, cover_m, junction_m)
    return c.problems


@dataclass
class _Check:
    """One route's check: the drive (``xy``, its arcs ``s``), the passages of the route's segment and the token
    waypoints; the three checks of the module docstring append to ``problems``."""

    route: object
    xy: np.ndarray
    s: np.ndarray
    graph: object
    passages: list
    tok_wps: list
    problems: list = field(default_factory=list)

    def fr(self, i: int) -> int:  # segment index -> sequence frame
        return int(self.route.start_frame + i)

    def match_tokens(self) -> dict[int, int]:
        """Token waypoints matched to passages, in order (passage index -> waypoint index)."""
        route, fr, passages = self.route, self.fr, self.passages
        matched: dict[int, int] = {}
        pi = 0
        for wi, w in enumerate(self.tok_wps):
            found = None
            for q in range(pi, len(passages)):
                p = passages[q]
                if p.node == w.junction and fr(p.index_in) <= w.frame:
                    found = q
                    if fr(p.index_out) <= w.frame <= fr(p.index_out) + 60:
                        break
            if found is None:
                self.problems.append(Problem(route.id, (route.start_frame, w.frame), f"token {w.token} names junction "
                                             f"{w.junction}, which the drive does not pass after the previous token's junction"))
                continue
            p = passages[found]
            want = branch_asked(w.token)
            if p.turn != want:
                self.problems.append(Problem(route.id, (fr(p.index_in), fr(p.index_out)), f"token {w.token} at junction "
                                             f"{p.node}, but the drive goes {p.turn} there ({math.degrees(p.angle):+.0f} deg)"))
            matched[found] = wi
            pi = found + 1
        return matched

    def untokened_passages(self, matched: dict[int, int]) -> None:
        """Passages with no token: straight on, and not offering the side of the token to come."""
        route, fr, s, xy = self.route, self.fr, self.s, self.xy
        for q, p in enumerate(self.passages):
            if q in matched:
                continue
            f0, f1 = fr(p.index_in), fr(p.index_out)
            if p.turn != "straight":
                self.problems.append(Problem(route.id, (f0, f1), f"the drive turns {p.turn} ({math.degrees(p.angle):+.0f} "
                                             f"deg) at junction {p.node}, which no token names"))
                continue
            pending = next((self.tok_wps[wi] for qq, wi in sorted(matched.items()) if qq > q), None)
            if pending is None:
                continue
            side = side_of(pending.token)
            if pending.token.startswith("T") and not self.graph.nodes[p.node].traffic_light:
                continue
            i0 = int(np.searchsorted(s, s[f0] - 12.0))
            hd = math.atan2(*(xy[f0] - xy[i0])[::-1]) if f0 > i0 else 0.0
            offered = self.graph.classify_branches(p.node, hd, arrived_by=p.road_in)
            if side in offered:
                self.problems.append(Problem(route.id, (f0, f1), f"the drive passes junction {p.node} straight on, which "
                                             f"offers a {side}, before the junction of token {pending.token} and with no "
                                             "token for it: the car would turn there"))

    def unnamed_turns(self, matched: dict[int, int], seg: np.ndarray, turn_deg: float, window_m: float, cover_m: float,
                      junction_m: float) -> None:
        """Heading changes of a turn: each must lie at a token's junction passage. A turn token owns the turns
        peaking within cover_m of its passage (a car cutting the corner turns before the junction disc); a skip
        token only a bend inside its own passage (a bent road carrying straight on)."""
        fr, s, passages, tok_wps = self.fr, self.s, self.passages, self.tok_wps
        spans = [(s[fr(passages[q].index_in)] - (cover_m if branch_asked(tok_wps[wi].token) != "straight" else 5.0),
                  s[fr(passages[q].index_out)] + (cover_m if branch_asked(tok_wps[wi].token) != "straight" else 5.0),
                  tok_wps[wi].token) for q, wi in matched.items()]
        passed = {p.node for p in passages}
        J = [(n.id, np.array([n.x, n.y])) for n in self.graph.nodes.values() if n.is_junction]
        for g0, g1, gp, deg in heading_turns(seg, turn_deg, window_m):
            at = s[fr(gp)]
            side = "left" if deg > 0 else "right"
            if any(e0 <= at <= e1 and branch_asked(t) in (side, "straight") for e0, e1, t in spans):
                continue
            P = seg[g0:g1 + 1]
            near = [j for j, c in J if float(np.min(np.linalg.norm(P - c, axis=1))) <= junction_m]
            # a turn beside a junction the drive does not pass through its disc is a turn at that junction with the
            # corner cut (junctions_passed does not list it, so neither the annotator nor a token saw it). A turn with
            # no junction near is a bend (no choice: the pointer consumes no token there), and one beside a junction
            # the drive passes is the road bending around that passage, whose token the checks above judge.
            cut = [j for j in near if j not in passed]
            if cut:
                self.problems.append(Problem(self.route.id, (fr(g0), fr(g1)), f"the heading changes {deg:+.0f} deg (a "
                                             f"{side} turn) beside junction {', '.join(map(str, cut))}, which the drive "
                                             "passes with the corner cut, and no token names that turn"))


REPLAY_PROFILES = ("clean", "kitti")  # the realism profiles the twins are replayed under (reports: both rows)


def twin_drive(seq: str, seed: int = 0, profile: str = "clean"):
    """The ground-truth drive (N, 2, world xy per frame) of KITTI ``seq`` and its twin's road graph under realism
    ``profile``, derived from the bundled poses exactly as the twin build derives it (no scans are simulated:
    about a second). Every profile has one road network, but the kitti profile moves the drive's roads and widens
    them, which can change how a passage at a junction between two branches is labelled."""
    from kitti_lang.data.kitti import read_calib, read_poses
    from kitti_lang.frames import cam2world_to_velo2world
    from kitti_lang.synth.build import _bundled
    from kitti_lang.synth.profiles import twin_profile
    from kitti_lang.synth.twin import twin_road_graph

    f = _bundled(seq)
    v = cam2world_to_velo2world(read_poses(f["poses"], "ground-truth poses"), read_calib(f["calib"])["Tr"])
    graph = twin_road_graph(v, twin_profile(profile, seq, seed).twin, seed, {"kind": "twin", "seq": seq, "seed": seed})
    return v[:, :2, 3], graph


def check_annotations(ann, xy: np.ndarray | None = None, graph=None,
                      profiles: tuple[str, ...] = REPLAY_PROFILES) -> list[Problem]:
    """Problems of every route of ``ann`` (an ``Annotations``): in ``graph`` along ``xy`` when given, else in the
    twin's graph under each of ``profiles`` (a route must be drivable as written in every world it is replayed
    in; a problem found only under some profiles names them)."""
    if xy is not None and graph is not None:
        return [p for r in ann.routes for p in check_route(r, xy, graph)]
    found: dict[tuple, list[str]] = {}
    for prof in profiles:
        xy_p, graph_p = twin_drive(ann.seq, profile=prof)
        for r in ann.routes:
            for p in check_route(r, xy_p, graph_p):
                found.setdefault((p.route, p.frames, p.what), []).append(prof)
    out = []
    for (rid, frames, what), profs in found.items():
        where = "" if len(profs) == len(profiles) else f" (realism profile {', '.join(profs)})"
        out.append(Problem(rid, frames, what + where))
    return out
