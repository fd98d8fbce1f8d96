"""Training and evaluation data of the waypoint networks: poses sampled on a world's lanes, the BEV queried
there exactly as the replay queries it (``MapDB.bev`` / ``MapDB.occupancy``), and labels from the road graph.

One sample = one pose and its BEV (semantic and occupancy), with for each of the 8 tokens the ground-truth
waypoint (ego frame), whether it is defined, its label and whether it is a branch decision
(:mod:`kitti_lang.truth.labels`); the goal point of every option (the encoder-decoder's "all plausible
goals"); and the scene labels. Pose sampling (:class:`SamplingSettings`): a lane of the road graph
(weighted by length, both directions), a position on it (a share ``junction_share`` within
``junction_zone_m`` before a junction), a lateral offset and a yaw perturbation. A pose whose BEV shows
little road around the ego (the map database never saw that street), or within ``MIN_ROAD_AHEAD_M`` of the
end of a dead end, is redrawn.

Datasets are cached in ``cache_dir()/datasets/<key>/`` (``data.npz`` + ``meta.json``) keyed by
``stable_hash`` of the worlds, settings, BEV spec, seed and each world's map-database key.
"""

from __future__ import annotations

import json
import math
import shutil
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from kitti_lang.config import cache_dir, stable_hash
from kitti_lang.data.labels import CHANNEL_INDEX
from kitti_lang.errors import ConfigError, DataError, KittiLangError
from kitti_lang.waypoint.inputs import occupancy_code
from kitti_lang.language.tokens import TOKENS
from kitti_lang.truth.labels import OPTIONS, RoadsError, goal_of, local_roads, resolve_option, scene_of
from kitti_lang.waypoint.goalmap import dedupe
from kitti_lang.waypoint.settings import LabelSettings, SamplingSettings

DATASET_VERSION = 1
ARRAYS = ("bev", "occ", "pose", "heading", "road", "dyaw", "lateral", "world", "base", "wp", "wp_valid", "wp_label",
          "wp_decision", "goals", "goals_valid", "scene")
MIN_ROAD_SHARE = 0.25  # of the 8 m x 8 m box around the ego, for a pose to count as observed
MIN_ROAD_AHEAD_M = 8.0  # no poses at the very end of a dead end


# ---- worlds ------------------------------------------------------------------------------------------------

@dataclass
class LabelWorld:
    """A world to sample: its road graph (labels only) and the BEV queries of its map database."""

    name: str
    graph: object
    bev: callable  # (x, y, yaw, spec) -> (H, W) uint8
    occupancy: callable  # (x, y, yaw, spec) -> (2, H, W) uint8
    source: dict = field(default_factory=dict)  # SourceInfo.as_dict() and the map database key
    key: str = ""  # what identifies the world's content, for cache keys

    def describe(self) -> str:
        return f"{self.name} ({self.source.get('kind', '?')})"


def parse_world(name: str) -> tuple[str, str | None]:
    """``'town1@kitti-random'`` -> ``('town1', 'kitti-random')``, ``'05'`` -> ``('05', None)`` (no suffix: the
    profile of ``$KITTI_LANG_PROFILE`` / sequences.yaml); an unknown profile is a one-line ConfigError."""
    from kitti_lang.config import split_world
    from kitti_lang.synth.profiles import PROFILES

    base, prof = split_world(name)
    if prof is not None and prof not in PROFILES:
        raise ConfigError(f"world {name!r}: unknown realism profile {prof!r} (profiles: {', '.join(PROFILES)})")
    return base, prof


def world_name(seq: str, profile: str | None) -> str:
    """The name a world's samples, datasets and records carry: the sequence or town, with ``@profile`` unless
    the world is clean (clean names, and so the clean datasets' cache keys, are those from before profiles)."""
    return seq if profile in (None, "clean") else f"{seq}@{profile}"


def open_world(name: str, progress=None) -> LabelWorld:
    """A town or the twin of a KITTI sequence, ``NAME`` or ``NAME@PROFILE`` (:func:`parse_world`): road graph +
    map database (built into the cache on first use). ``LabelWorld.name`` names the profile it was built under
    (:func:`world_name`), also when the profile came from ``$KITTI_LANG_PROFILE``."""
    from kitti_lang.mapdb import MapDB
    from kitti_lang.sources import open_sequence
    from kitti_lang.truth import load_road_graph

    base, prof = parse_world(name)
    seq, info = open_sequence(base, progress=progress, profile=prof)
    if info.kind == "kitti":
        raise DataError(info.root / "sequences" / info.seq, "real KITTI has no road graph to label waypoints with; "
                        "the waypoint datasets use the synthetic towns and twins (unset KITTI_ROOT or --root)")
    graph = load_road_graph(seq)
    db = MapDB.for_sequence(seq, info, poses="gt", progress=progress)
    meta = getattr(db, "meta", {}) or {}
    key = stable_hash({"db": str(getattr(db, "path", "")), "graph": graph.summary(), "meta": meta.get("key", "")})
    src = {**info.as_dict(), "mapdb": str(getattr(db, "path", ""))}
    return LabelWorld(world_name(info.seq, info.profile), graph, db.bev, db.occupancy, src, key)


# ---- the data --------------------------------------------------------------------------------------------

@dataclass
class WgnData:
    """Arrays of N samples (see the module docstring); ``worlds[world[i]]`` names sample i's world."""

    bev: np.ndarray  # (N, H, W) uint8 channel index
    occ: np.ndarray  # (N, H, W) uint8 occupancy code (0 unseen, 1 free, 2 occupied)
    pose: np.ndarray  # (N, 3) float64 ego pose (x, y, yaw) incl. perturbation
    heading: np.ndarray  # (N,) travel heading of the lane
    road: np.ndarray  # (N,) int32 road id
    dyaw: np.ndarray  # (N,) yaw perturbation (rad)
    lateral: np.ndarray  # (N,) lateral offset (m, + left)
    world: np.ndarray  # (N,) int16 index into worlds
    base: np.ndarray  # (N,) int32 base pose index (eval sets: one base pose at several yaws)
    wp: np.ndarray  # (N, 8, 2) float32 GT waypoint per token (ego)
    wp_valid: np.ndarray  # (N, 8) bool
    wp_label: np.ndarray  # (N, 8) int8 index into OPTIONS
    wp_decision: np.ndarray  # (N, 8) bool
    goals: np.ndarray  # (N, 4, 2) float32 GT point per option (OPTIONS order), ego
    goals_valid: np.ndarray  # (N, 4) bool (deduplicated)
    scene: np.ndarray  # (N, 6) float32 SceneLabels.as_array()
    worlds: list[str] = field(default_factory=list)
    meta: dict = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.bev)

    def subset(self, idx) -> "WgnData":
        idx = np.asarray(idx)
        return WgnData(**{a: getattr(self, a)[idx] for a in ARRAYS}, worlds=list(self.worlds), meta=dict(self.meta))

    @staticmethod
    def concat(parts: list["WgnData"]) -> "WgnData":
        worlds: list[str] = []
        arrays = {a: [] for a in ARRAYS}
        base_off = 0
        for p in parts:
            remap = np.array([worlds.index(w) if w in worlds else (worlds.append(w) or len(worlds) - 1) for w in p.worlds],
                             dtype=np.int16)
            for a in ARRAYS:
                v = getattr(p, a)
                if a == "world":
                    v = remap[v] if len(v) else v
                elif a == "base":
                    v = v + base_off
                arrays[a].append(v)
            base_off += int(p.base.max()) + 1 if len(p) else 0
        meta = {"parts": [p.meta for p in parts]}
        return WgnData(**{a: np.concatenate(v) for a, v in arrays.items()}, worlds=worlds, meta=meta)

    def save(self, folder: Path) -> None:
        np.savez_compressed(folder / "data.npz", **{a: getattr(self, a) for a in ARRAYS})
        (folder / "meta.json").write_text(json.dumps({**self.meta, "worlds": self.worlds}, indent=2, default=str) + "\n")

    @classmethod
    def load(cls, folder: Path) -> "WgnData":
        try:
            z = np.load(folder / "data.npz")
            meta = json.loads((folder / "meta.json").read_text())
            arrays = {a: z[a] for a in ARRAYS}
        except (OSError, KeyError, ValueError, json.JSONDecodeError) as e:
            raise DataError(folder, f"unreadable waypoint dataset ({e}); delete the folder to rebuild it") from None
        return cls(**arrays, worlds=list(meta.pop("worlds", [])), meta=meta)

    def summary(self) -> dict:
        dec = self.wp_decision & self.wp_valid
        return {"samples": len(self), "worlds": {w: int((self.world == i).sum()) for i, w in enumerate(self.worlds)},
                "junction_in_view": int(self.scene[:, 0].sum()), "labels_valid": int(self.wp_valid.sum()),
                "labels_decision": int(dec.sum()),
                "labels_by_option": {o: int(((self.wp_label == k) & self.wp_valid).sum()) for k, o in enumerate(OPTIONS)}}


# ---- sampling ---------------------------------------------------------------------------------------------

def _lanes(graph) -> tuple[list[tuple[int, int]], np.ndarray]:
    lanes, lengths = [], []
    for r in sorted(graph.roads.values(), key=lambda r: r.id):
        for a in (r.u, r.v):
            lanes.append((r.id, a))
            lengths.append(r.length)
    return lanes, np.asarray(lengths)


SKEW_ARM_M = 16.0  # an arm's direction is read this far out from the junction centre


def junction_skew_deg(graph, node: int, at_m: float = SKEW_ARM_M) -> float:
    """Largest skew over a junction's arms: the angle between an arm's direction ``at_m`` out from the centre
    and the chord of its road (a bent road leaving the junction off the grid, like town2's road 16 at node 5,
    gives ~25 deg; town1's arms stay within ~13 deg). 0 for a node that is not a junction."""
    if not graph.nodes[node].is_junction:
        return 0.0
    worst = 0.0
    for r in graph.roads.values():
        if node not in (r.u, r.v):
            continue
        P = r.oriented(node)
        s = np.r_[0.0, np.cumsum(np.hypot(*np.diff(P, axis=0).T))]
        k = min(int(np.searchsorted(s, at_m)), len(P) - 1)
        d, c = P[k] - P[0], P[-1] - P[0]
        if not (np.any(d) and np.any(c)):
            continue
        a = abs((math.degrees(math.atan2(d[1], d[0]) - math.atan2(c[1], c[0])) + 180.0) % 360.0 - 180.0)
        worst = max(worst, a)
    return worst


def skewed_lanes(graph, lanes, min_deg: float) -> np.ndarray:
    """Mask over ``lanes`` ((road, from_node)): the lane's far node is a junction with skew >= ``min_deg``."""
    skew = {n: junction_skew_deg(graph, n) for n in graph.nodes}
    out = []
    for rid, a in lanes:
        r = graph.roads[rid]
        b = r.v if a == r.u else r.u
        out.append(skew[b] >= min_deg)
    return np.asarray(out, bool)


def _lane_pose(graph, road: int, from_node: int, s: float, lateral: float) -> tuple[np.ndarray, float]:
    """World point at arc ``s`` along the right lane of ``road`` driven from ``from_node`` (+ lateral, left)."""
    from kitti_lang.truth.polyline import arc_lengths, point_at

    r = graph.roads[road]
    P = r.oriented(from_node)
    S = arc_lengths(P)
    p = point_at(P, S, s)
    q = point_at(P, S, min(s + 0.5, S[-1])) - point_at(P, S, max(s - 0.5, 0.0))
    h = math.atan2(q[1], q[0])
    left = np.array([-math.sin(h), math.cos(h)])
    return p + left * (lateral - r.drive_offset), h


def observed(bev: np.ndarray, spec) -> bool:
    """Enough road or lane marking in the 8 m x 8 m box around the ego (the map database saw this street)."""
    r0, c0 = spec.ego_row, spec.ego_col
    h = int(round(4.0 / spec.resolution))
    box = bev[max(0, r0 - h):r0 + h, max(0, c0 - h):c0 + h]
    road = (box == CHANNEL_INDEX["road"]) | (box == CHANNEL_INDEX["lane_marking"])
    return bool(box.size) and road.mean() >= MIN_ROAD_SHARE


def label_pose(graph, road: int, xy: np.ndarray, heading: float, pose, spec, labels: LabelSettings):
    """(LocalRoads, wp (8,2), valid (8,), label (8,), decision (8,), goals (4,2), goals_valid (4,), scene (6,))."""
    roads = local_roads(graph, xy, heading, labels, road=road)
    wp = np.zeros((len(TOKENS), 2), np.float32)
    valid = np.zeros(len(TOKENS), bool)
    lab = np.zeros(len(TOKENS), np.int8)
    dec = np.zeros(len(TOKENS), bool)
    per_opt = {}
    for o in roads.routes:
        per_opt[o] = goal_of(roads, o, pose, spec, labels)
    for k, t in enumerate(TOKENS):
        o = resolve_option(t, roads)
        if o is None:
            continue
        g = per_opt[o]
        wp[k], valid[k], lab[k], dec[k] = g.ego, True, OPTIONS.index(g.label), g.decision
    goals = np.zeros((len(OPTIONS), 2), np.float32)
    gv = np.zeros(len(OPTIONS), bool)
    for o, g in per_opt.items():
        goals[OPTIONS.index(o)], gv[OPTIONS.index(o)] = g.ego, True
    gv = dedupe(goals, gv)
    return roads, wp, valid, lab, dec, goals, gv, scene_of(roads, pose, spec).as_array()


_DTYPES = {"bev": np.uint8, "occ": np.uint8, "pose": np.float64, "heading": np.float64, "road": np.int32,
           "dyaw": np.float32, "lateral": np.float32, "world": np.int16, "base": np.int32, "wp": np.float32,
           "wp_valid": bool, "wp_label": np.int8, "wp_decision": bool, "goals": np.float32, "goals_valid": bool,
           "scene": np.float32}  # the arrays of WgnData as sample_world stores them


def _render_base(world: LabelWorld, rid: int, xy: np.ndarray, heading: float, lat: float, yaws: list[float],
                 base: int, spec, labels: LabelSettings, rows: dict[str, list]) -> bool:
    """Append one sample per yaw perturbation of the base pose (``xy``, ``heading`` on road ``rid``) to ``rows``;
    False (nothing appended) when the first BEV shows too little of the map to label."""
    g = world.graph
    for i, dyaw in enumerate(yaws):
        pose = (float(xy[0]), float(xy[1]), float(heading + dyaw))
        bev = world.bev(*pose, spec)
        if i == 0 and not observed(bev, spec):
            return False
        _, wp, valid, lab, dec, goals, gv, scene = label_pose(g, rid, xy, heading, pose, spec, labels)
        occ = occupancy_code(world.occupancy(*pose, spec))
        for k, v in (("bev", bev), ("occ", occ), ("pose", np.array(pose)), ("heading", heading), ("road", rid),
                     ("dyaw", dyaw), ("lateral", lat), ("world", 0), ("base", base), ("wp", wp),
                     ("wp_valid", valid), ("wp_label", lab), ("wp_decision", dec), ("goals", goals),
                     ("goals_valid", gv), ("scene", scene)):
            rows[k].append(v)
    return True


def sample_world(world: LabelWorld, n: int, sampling: SamplingSettings, labels: LabelSettings, spec, seed: int,
                 yaws_deg: tuple[float, ...] | None = None, lateral: bool = True, progress=None) -> WgnData:
    """``n`` base poses of ``world``. With ``yaws_deg`` (evaluation), each base pose is rendered at every
    |perturbation| in the list (random sign); otherwise once with a uniform perturbation in +-max_yaw_deg."""
    rng = np.random.default_rng(seed)
    g = world.graph
    lanes, lengths = _lanes(g)
    if not lanes:
        raise DataError(world.name, "road graph has no roads to sample")
    prob = lengths / lengths.sum()
    rows: dict[str, list] = {a: [] for a in ARRAYS}
    n_near = int(round(n * sampling.junction_share))
    skew_mask = skewed_lanes(g, lanes, sampling.skew_min_deg) if sampling.skew_share > 0 else np.zeros(len(lanes), bool)
    n_skew = int(round(n_near * sampling.skew_share)) if skew_mask.any() else 0
    skew_prob = np.where(skew_mask, lengths, 0.0) / max(float(lengths[skew_mask].sum()), 1e-9) if n_skew else None
    want = {"near": n_near - n_skew, "far": n - n_near, "skew": n_skew}
    have = {"near": 0, "far": 0, "skew": 0}
    tries, base = 0, 0
    t0 = time.time()
    max_tries = 60 * n + 1000
    while base < n:
        tries += 1
        if tries > max_tries:
            raise DataError(world.name, f"could only sample {base} of {n} observed poses in {tries} tries "
                                        "(is the map database empty or the road graph off the map?)")
        skew_draw = have["skew"] < want["skew"]
        li = int(rng.choice(len(lanes), p=skew_prob if skew_draw else prob))
        rid, a = lanes[li]
        # a skew draw: within the junction zone before the lane's (skewed) far junction
        s = float(rng.uniform(max(0.0, lengths[li] - sampling.junction_zone_m - 2.0) if skew_draw else 0.0, lengths[li]))
        lat = float(rng.uniform(-sampling.max_lateral_m, sampling.max_lateral_m)) if lateral else 0.0
        xy, heading = _lane_pose(g, rid, a, s, lat)
        try:
            roads0 = local_roads(g, xy, heading, labels, road=rid)
        except (RoadsError, KittiLangError):
            continue
        j = roads0.junction
        if j is not None and j.distance_m < sampling.min_before_junction_m:
            continue
        if j is None and float(roads0.routes["ahead"].s[-1]) < MIN_ROAD_AHEAD_M:
            continue  # the end of a dead end: nothing to drive to
        bucket = "near" if (j is not None and j.distance_m <= sampling.junction_zone_m) else "far"
        if skew_draw:
            r = g.roads[rid]
            if bucket != "near" or j.node != (r.v if a == r.u else r.u):
                continue
            bucket = "skew"
        if have[bucket] >= want[bucket]:
            continue
        yaws = [math.radians(y) * rng.choice([-1, 1]) for y in yaws_deg] if yaws_deg else \
            [math.radians(rng.uniform(-sampling.max_yaw_deg, sampling.max_yaw_deg))]
        if not _render_base(world, rid, xy, heading, lat, yaws, base, spec, labels, rows):
            continue
        have[bucket] += 1
        base += 1
        if progress is not None and (base % 50 == 0 or base == n):
            progress(base, n, f"sampling {world.name}")
    arrays = {k: np.asarray(v, dtype=_DTYPES[k]) for k, v in rows.items()}
    meta = {"world": world.name, "source": world.source, "base_poses": n, "samples": int(len(arrays["bev"])),
            "tries": tries, "seconds": round(time.time() - t0, 1), "seed": seed,
            "yaws_deg": list(yaws_deg) if yaws_deg else None,
            "skew": {"lanes": int(skew_mask.sum()), "poses": have["skew"]} if sampling.skew_share > 0 else None}
    return WgnData(**arrays, worlds=[world.name], meta=meta)


# ---- cache ------------------------------------------------------------------------------------------------

def _unkeyed(sampling: SamplingSettings, graph=None) -> set[str]:
    """Sampling fields left out of the cache key: ``poses`` (``n`` is keyed), and the skew fields while they
    change nothing: ``skew_share`` 0, or a world without skewed junctions (so datasets cached before the
    option existed keep their keys)."""
    inert = sampling.skew_share == 0 or (graph is not None and not skewed_lanes(graph, _lanes(graph)[0],
                                                                                  sampling.skew_min_deg).any())
    return {"poses"} | ({"skew_share", "skew_min_deg"} if inert else set())


def dataset_key(world: LabelWorld, n: int, sampling: SamplingSettings, labels: LabelSettings, spec, seed: int,
                yaws_deg, lateral: bool) -> str:
    return stable_hash({"v": DATASET_VERSION, "world": world.name, "world_key": world.key, "n": n,
                        "sampling": sampling.model_dump(mode="json", exclude=_unkeyed(sampling, world.graph)), "labels": labels.model_dump(mode="json"),
                        "spec": spec.as_dict(), "seed": seed, "yaws": list(yaws_deg) if yaws_deg else None,
                        "lateral": lateral})


def cached_world_data(world: LabelWorld, n: int, sampling: SamplingSettings, labels: LabelSettings, spec, seed: int,
                      yaws_deg=None, lateral: bool = True, progress=None, use_cache: bool = True) -> tuple[WgnData, str]:
    """:func:`sample_world` through the cache. Returns (data, key)."""
    key = dataset_key(world, n, sampling, labels, spec, seed, yaws_deg, lateral)
    folder = cache_dir() / "datasets" / f"{world.name}-{key}"
    if use_cache and (folder / "data.npz").is_file():
        d = WgnData.load(folder)
        d.meta["cache"] = str(folder)
        return d, key
    d = sample_world(world, n, sampling, labels, spec, seed, yaws_deg, lateral, progress)
    d.meta["key"] = key
    if use_cache:
        folder.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{folder.name}-", dir=folder.parent))
        try:
            d.save(tmp)
            if folder.exists():
                shutil.rmtree(folder)
            tmp.rename(folder)
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        d.meta["cache"] = str(folder)
    return d, key
