"""Route annotations: ``annotations/NN.yaml``, one file per KITTI sequence.

A route is a stretch of the real drive (start and end frame) with the instruction a person would give
for it, its token encoding, and the ground-truth waypoints the car must pass: one per junction where a
token applies (where the drive turned, or went straight past the side it is told to skip) and the
destination. Schema (validated with pydantic; an unknown key or a bad value is a one-line error)::

    schema: kitti-lang/annotations-1
    seq: "00"
    made_by: {command: ..., twin: {...}, generator: ...}
    routes:
      - id: 00-r01
        start_frame: 120
        end_frame: 480
        instruction: Take the second right, then turn left at the lights.
        encoding: [NR, R, TL]
        waypoints:
          - {frame: 210, x: 12.3, y: -40.1, token: NR, junction: 12}
          - {frame: 480, x: 80.5, y: -95.0, token: null}    # destination

``generate_routes`` makes them from the ground-truth trajectory and the twin's road graph (the road
graph is an answer key: annotation and metrics only, never the replay loop).

Which file a command reads (:func:`resolve_annotations`): ``--annotations FILE_OR_DIR`` >
``$KITTI_LANG_ANNOTATIONS`` (a file or a folder of ``NN.yaml``) > the annotations packaged with kitti-lang
(``kitti_lang/resources/annotations``: in a checkout a link to the top-level ``annotations/`` folder, their
source; copied into the sdist and wheel at build time). Every output names the file it used.
"""

from __future__ import annotations

import hashlib
import math
import os
import random
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from kitti_lang.errors import ConfigError
from kitti_lang.language.tokens import TOKENS, side_of

SCHEMA = "kitti-lang/annotations-1"
ANNOTATIONS_ENV = "KITTI_LANG_ANNOTATIONS"


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class Waypoint(_Strict):
    frame: int = Field(ge=0)
    x: float
    y: float
    token: str | None = None
    junction: int | None = None

    @field_validator("token")
    @classmethod
    def _token(cls, v):
        if v is not None and v not in TOKENS:
            raise ValueError(f"unknown token {v!r}; tokens are {' '.join(TOKENS)}")
        return v


class Route(_Strict):
    id: str
    start_frame: int = Field(ge=0)
    end_frame: int = Field(ge=0)
    instruction: str = Field(min_length=2)
    encoding: list[str] = Field(min_length=1, max_length=15)
    waypoints: list[Waypoint] = Field(min_length=1)
    turns: int = Field(ge=0, le=3)  # 0: a straight drive past junctions (KITTI 01 has almost no turns)
    length_m: float = Field(gt=0)

    @field_validator("encoding")
    @classmethod
    def _encoding(cls, v):
        bad = [t for t in v if t not in TOKENS]
        if bad:
            raise ValueError(f"unknown token(s) {bad}; tokens are {' '.join(TOKENS)}")
        return v

    @model_validator(mode="after")
    def _consistent(self):
        if self.end_frame <= self.start_frame:
            raise ValueError(f"route {self.id}: end_frame {self.end_frame} is not after start_frame {self.start_frame}")
        if self.waypoints[-1].token is not None:
            raise ValueError(f"route {self.id}: the last waypoint is the destination and carries no token")
        toks = [w.token for w in self.waypoints[:-1]]
        if toks != self.encoding:
            raise ValueError(f"route {self.id}: waypoint tokens {toks} differ from the encoding {self.encoding}")
        for w in self.waypoints:
            if not (self.start_frame < w.frame <= self.end_frame):
                raise ValueError(f"route {self.id}: waypoint frame {w.frame} is outside the route "
                                 f"(frames {self.start_frame}-{self.end_frame})")
        if any(b.frame < a.frame for a, b in zip(self.waypoints, self.waypoints[1:])):
            raise ValueError(f"route {self.id}: waypoint frames {[w.frame for w in self.waypoints]} are not in driving order")
        return self


class Annotations(_Strict):
    schema_: str = Field(SCHEMA, alias="schema")
    seq: str
    made_by: dict = {}
    routes: list[Route] = Field(min_length=1)

    model_config = ConfigDict(extra="forbid", populate_by_name=True)

    @model_validator(mode="after")
    def _unique_ids(self):
        seen = set()
        for r in self.routes:
            if r.id in seen:
                raise ValueError(f"route id {r.id!r} appears twice (its outputs would overwrite each other)")
            seen.add(r.id)
        return self

    def route(self, route_id: str) -> Route:
        for r in self.routes:
            if r.id == route_id:
                return r
        raise ConfigError(f"no route {route_id!r} in annotations of sequence {self.seq}; routes: {', '.join(r.id for r in self.routes)}")


def annotations_dir() -> Path:
    """The annotations packaged with kitti-lang (in a checkout: the top-level ``annotations/``, via a link)."""
    return Path(str(resources.files("kitti_lang") / "resources" / "annotations"))


@dataclass(frozen=True)
class AnnotationsFile:
    """The annotations file of one sequence and where the choice came from: ``--annotations``,
    ``$KITTI_LANG_ANNOTATIONS`` or ``packaged``."""

    seq: str
    path: Path
    origin: str

    def as_dict(self) -> dict:
        """For outputs: the file, the origin and the first 16 hex digits of the file's SHA-256."""
        digest = hashlib.sha256(self.path.read_bytes()).hexdigest()[:16] if self.path.is_file() else None
        return {"path": str(self.path), "origin": self.origin, "sha256": digest}

    def describe(self) -> str:
        return f"annotations of {self.seq}: {self.path} ({self.origin})"


def resolve_annotations(seq: str, given: str | Path | None = None) -> AnnotationsFile:
    """The annotations file of ``seq``: ``given`` (--annotations) > $KITTI_LANG_ANNOTATIONS > the packaged
    ones. A folder means its ``NN.yaml``; a file is used as it is (it must be the annotations of ``seq``)."""
    env = os.environ.get(ANNOTATIONS_ENV)
    if given:
        base, origin = Path(given).expanduser(), "--annotations"
    elif env:
        base, origin = Path(env).expanduser(), f"${ANNOTATIONS_ENV}"
    else:
        base, origin = annotations_dir(), "packaged"
    path = base / f"{seq}.yaml" if base.is_dir() else base
    return AnnotationsFile(seq, path.resolve(), origin)


def load_annotations(seq: str, path: str | Path | AnnotationsFile | None = None) -> Annotations:
    """The validated annotations of ``seq``; ``path`` is a file, a folder of ``NN.yaml``, an
    :class:`AnnotationsFile`, or None (see :func:`resolve_annotations`)."""
    ref = path if isinstance(path, AnnotationsFile) else resolve_annotations(seq, path)
    if not ref.path.is_file():
        raise ConfigError(f"{ref.path}: no annotations for sequence {seq} ({ref.origin}; make them with: "
                          f"kitti-lang annotate --seq {seq})")
    from kitti_lang.config import read_yaml, validate

    raw = read_yaml(ref.path)
    if not isinstance(raw, dict):
        raise ConfigError(f"{ref.path}: expected a mapping (schema, seq, routes) at the top level")
    ann = validate(Annotations, raw, ref.path)
    if ann.seq != seq:
        raise ConfigError(f"{ref.path}: these are the annotations of sequence {ann.seq}, not {seq} ({ref.origin})")
    return ann


WAYPOINT_TOLERANCE_M = 5.0


def check_against_drive(ann: Annotations, path: str | Path | None, xy: np.ndarray, what: str = "ground-truth poses") -> None:
    """Frames must lie within the sequence (``xy``: its drive, one row per frame) and every waypoint's x, y
    within ``WAYPOINT_TOLERANCE_M`` of the drive at its frame (the file records where the car was)."""
    path = path or f"annotations/{ann.seq}.yaml"
    n = len(xy)
    for r in ann.routes:
        for name, f in (("end_frame", r.end_frame), *(("waypoint frame", w.frame) for w in r.waypoints)):
            if f >= n:
                raise ConfigError(f"{path}: route {r.id}: {name} {f} is beyond the {n} frames of sequence {ann.seq}")
        for w in r.waypoints:
            d = float(np.hypot(w.x - xy[w.frame, 0], w.y - xy[w.frame, 1]))
            if not d <= WAYPOINT_TOLERANCE_M:
                raise ConfigError(f"{path}: route {r.id}: waypoint at frame {w.frame} (x {w.x:g}, y {w.y:g}) is "
                                  f"{d:.3g} m from the drive at that frame ({what}); expected within "
                                  f"{WAYPOINT_TOLERANCE_M:g} m")


def save_annotations(ann: Annotations, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    data = ann.model_dump(mode="json", by_alias=True)
    header = ("# Route annotations for KITTI sequence %s: made by `kitti-lang annotate`, then reviewed.\n"
              "# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).\n" % ann.seq)
    from kitti_lang.safeio import atomic_write_text

    return atomic_write_text(path, header + yaml.safe_dump(data, sort_keys=False, width=120))


# ---- generation ------------------------------------------------------------------------------------------

SIDE = {"left": "L", "right": "R"}
_ORD = {1: "first", 2: "second", 3: "third", 4: "fourth", 5: "fifth"}


def _phrase_turn(side: str, n: int, signal: bool, r: random.Random) -> str:
    word = side_of(side)
    if signal:
        if n == 1:
            opts = [f"turn {word} at the traffic lights", f"take a {word} at the signal", f"go {word} at the lights"]
        else:
            many = {2: "one set of lights", 3: "two sets of lights", 4: "three sets of lights", 5: "four sets of lights"}[n]
            opts = [f"turn {word} at the {_ORD[n]} set of lights", f"take a {word} at the {_ORD[n]} traffic light",
                    f"go straight through {many} and turn {word} at the next signal"]
    else:
        if n == 1:
            opts = [f"take the first {word}", f"turn {word} at the next junction", f"hang a {word} at the first opportunity",
                    f"take a {word} at the next intersection"]
        else:
            many = {2: "", 3: "two ", 4: "three ", 5: "four "}[n]
            opts = [f"take the {_ORD[n]} {word}", f"turn {word} at the {_ORD[n]} opportunity",
                    f"skip the first {many}{word}{'s' if n > 2 else ''} and take the next one"]
    return r.choice(opts)


def render_instruction(groups: list[tuple[str, int, bool]], r: random.Random) -> str:
    """Words for turn groups ``(side, n, signal)``: 'take the second right, then turn left at the lights'."""
    parts = [_phrase_turn(side, n, sig, r) for side, n, sig in groups]
    joiners = [", then ", " and then ", ", after that ", ". Then "]
    text = parts[0]
    for p in parts[1:]:
        text += r.choice(joiners) + p
    opener = r.choice(["", "", "Please ", "Okay, ", "Go down this road and "])
    closer = r.choice(["", ".", ". That's it.", ", and you're there.", ". Stop after the turn."])
    text = opener + text + closer
    return text[0].upper() + text[1:]


def render_skips(side: str, n: int, r: random.Random) -> str:
    """Words for a straight drive past ``n`` junctions offering ``side``: 'don't take the next two rights'."""
    word = side_of(side)
    many = {1: "the next", 2: "the next two", 3: "the next three", 4: "the next four"}[n]
    plural = "s" if n > 1 else ""
    opts = [f"Keep going straight and don't take {many} {word}{plural}.", f"Stay on this road, ignore {many} {word} turn{plural}.",
            f"Go straight on, skip {many} {word}{plural}.", f"Just keep straight past {many} {word}{plural}."]
    return r.choice(opts)


def generate_skip_routes(seq: str, xy: np.ndarray, graph, seed: int = 0, lead_m: float = 30.0, tail_m: float = 20.0,
                         min_lead_m: float = 15.0, first_id: int = 1) -> list[Route]:
    """Routes without a turn, for drives that hardly turn: pass 1-3 junctions offering one side, straight
    through. Tokens N? for each such junction (TN? is not used: the instruction names no signal)."""
    r = random.Random(seed + 7919)
    s = _arc(xy)
    passages = [p for p in graph.junctions_passed(xy) if p.turn in ("left", "right", "straight")]
    routes, i, rid = [], 0, first_id
    while i < len(passages):
        if passages[i].turn != "straight":
            i += 1
            continue
        def offered(p):
            a = max(0, int(np.searchsorted(s, s[p.index_in] - 12.0)))
            h = math.atan2(*(xy[p.index_in] - xy[a])[::-1]) if p.index_in > a else 0.0
            return set(graph.classify_branches(p.node, h, arrived_by=p.road_in))

        sides = [sd for sd, w in (("L", "left"), ("R", "right")) if w in offered(passages[i])]
        if not sides:
            i += 1
            continue
        side = r.choice(sides)  # the first junction of the route offers the side it names
        word = side_of(side)
        want = r.randint(1, 3)
        picked, j = [], i
        while j < len(passages) and passages[j].turn == "straight" and len(picked) < want:
            if word in offered(passages[j]):
                picked.append(passages[j])
            j += 1
        if not picked:
            i = j
            continue
        first, last = picked[0], picked[-1]
        start = int(max(0, np.searchsorted(s, s[first.index_in] - lead_m)))
        if routes:
            start = max(start, routes[-1].end_frame + 1)
        k = passages.index(first)
        if k > 0:
            start = max(start, int(np.searchsorted(s, s[passages[k - 1].index_out] + 5.0)))
        nxt = passages.index(last) + 1
        end_s = s[last.index_out] + tail_m
        if nxt < len(passages):
            end_s = min(end_s, s[passages[nxt].index_in] - 10.0)
        end = int(min(len(xy) - 1, np.searchsorted(s, end_s)))
        if s[first.index_in] - s[min(start, first.index_in)] < min_lead_m or s[end] - s[last.index_out] < 8.0:
            i = j
            continue
        tok = "N" + side
        wps = [Waypoint(frame=int(min(len(xy) - 1, np.searchsorted(s, s[p.index_out] + 3.0))), x=0, y=0, token=tok,
                        junction=p.node) for p in picked]
        wps = [w.model_copy(update={"x": round(float(xy[w.frame, 0]), 2), "y": round(float(xy[w.frame, 1]), 2)}) for w in wps]
        wps.append(Waypoint(frame=end, x=round(float(xy[end, 0]), 2), y=round(float(xy[end, 1]), 2)))
        routes.append(Route(id=f"{seq}-s{rid:02d}", start_frame=start, end_frame=end, instruction=render_skips(side, len(picked), r),
                            encoding=[tok] * len(picked), waypoints=wps, turns=0, length_m=round(float(s[end] - s[start]), 1)))
        rid += 1
        i = passages.index(last) + 1
    return routes


def _arc(xy: np.ndarray) -> np.ndarray:
    return np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))]


def generate_routes(seq: str, xy: np.ndarray, graph, seed: int = 0, lead_m: float = 30.0, tail_m: float = 25.0,
                    max_turns: int = 3, min_gap_m: float = 10.0, turns: int | None = None,
                    min_lead_m: float = 15.0) -> list[Route]:
    """Routes of 1-3 turns along the drive ``xy`` (N, 2; one row per frame) through ``graph``.

    Each turn group is: the junctions passed straight that offer the side of the coming turn (skips), then
    the turn. With probability 1/2, when the turn junction has a traffic light, the group is told by signals
    (only signalled junctions count). Routes do not overlap and end ``tail_m`` after their last turn, before
    the next junction. ``turns`` fixes the number of turns per route (default: 1-3 at random)."""
    r = random.Random(seed)
    s = _arc(xy)
    passages = [p for p in graph.junctions_passed(xy) if p.turn in ("left", "right", "straight")]
    if not passages:
        return []
    info = []
    for p in passages:
        a = max(0, int(np.searchsorted(s, s[p.index_in] - 12.0)))
        h = math.atan2(*(xy[p.index_in] - xy[a])[::-1]) if p.index_in > a else 0.0
        offered = set(graph.classify_branches(p.node, h, arrived_by=p.road_in))
        info.append((p, offered, graph.nodes[p.node].traffic_light))
    routes: list[Route] = []
    i = 0
    rid = 1
    while i < len(info):
        # pick how many turns this route should have (1-3), then collect groups greedily
        want = turns or (r.choice([1, 1, 2, 2, 3]) if max_turns >= 3 else r.randint(1, max_turns))
        groups, tokens, wps = [], [], []
        j = i
        start_idx = info[i][0].index_in
        while j < len(info) and len(groups) < want:
            # find next turn from j
            k = j
            while k < len(info) and info[k][0].turn == "straight":
                k += 1
            if k >= len(info):
                break
            p_turn, off_turn, light_turn = info[k]
            side = SIDE[p_turn.turn]
            word = p_turn.turn
            by_signal = light_turn and r.random() < 0.5
            skips = [(pp, of, lt) for pp, of, lt in info[j:k] if word in of and (lt or not by_signal)]
            if len(skips) > 4:
                break  # nobody says "take the sixth right"
            for pp, of, lt in skips:
                tok = ("TN" if by_signal else "N") + side
                tokens.append(tok)
                wps.append((pp, tok))
            tok = ("T" if by_signal else "") + side
            tokens.append(tok)
            wps.append((p_turn, tok))
            groups.append((side, len(skips) + 1, by_signal))
            j = k + 1
        if not groups or len(tokens) > 15 or (turns and len(groups) != turns):
            i = max(j, i + 1)
            continue
        last = wps[-1][0]
        end_s = s[last.index_out] + tail_m
        if j < len(info):
            end_s = min(end_s, s[info[j][0].index_in] - min_gap_m)
        end = int(min(len(xy) - 1, np.searchsorted(s, end_s)))
        start = int(max(0, np.searchsorted(s, s[start_idx] - lead_m)))
        if routes:
            start = max(start, routes[-1].end_frame + 1)
        if i > 0:  # the lead-in must not pass the previous junction: its decision is not in the instruction
            start = max(start, int(np.searchsorted(s, s[info[i - 1][0].index_out] + 5.0)))
        if s[end] - s[last.index_out] < 8.0 or s[start_idx] - s[min(start, start_idx)] < min_lead_m:
            i = j  # groups is non-empty here, so j > i
            continue
        waypoints = []
        for pp, tok in wps:
            f = int(min(len(xy) - 1, np.searchsorted(s, s[pp.index_out] + 3.0)))
            waypoints.append(Waypoint(frame=f, x=round(float(xy[f, 0]), 2), y=round(float(xy[f, 1]), 2), token=tok, junction=pp.node))
        waypoints.append(Waypoint(frame=end, x=round(float(xy[end, 0]), 2), y=round(float(xy[end, 1]), 2)))
        routes.append(Route(id=f"{seq}-r{rid:02d}", start_frame=start, end_frame=end,
                            instruction=render_instruction(groups, r), encoding=tokens, waypoints=waypoints,
                            turns=len(groups), length_m=round(float(s[end] - s[start]), 1)))
        rid += 1
        i = j
    return routes
