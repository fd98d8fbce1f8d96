"""Table VI: waypoint correctness under heading (and lateral) perturbation at annotated decision points.

"A 30 deg perturbation implies the car is offset from the road direction by 30 deg." For every annotated
decision point of the chosen sequences (a junction where a token applies, from ``annotations/NN.yaml``) the
car is placed on the reference drive ``d`` metres before the junction (``d`` drawn per seed), its heading
rotated by +theta and -theta (and its position shifted sideways by each lateral offset), the map queried,
the waypoint predicted for the token, and judged against the road graph of the sequence's twin (the
twin's roads follow the real trajectory, so it judges real KITTI too): correct when the waypoint lies on
the branch the token asks for (:func:`kitti_lang.waypoint.metrics.judge`).
"""

from __future__ import annotations

import math
import random
import zlib
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator

if TYPE_CHECKING:
    import pandas as pd


class SweepSettings(BaseModel):
    model_config = ConfigDict(extra="forbid")

    seqs: list[str] = ["00", "01", "02", "03"]
    angles: list[float] = [0, 10, 20, 30, 40, 50, 60]
    lateral: list[float] = Field([0.0, -1.5, 1.5], description="sideways offsets (m, + = left)")
    models: list[str] = ["cnn-d", "ed", "ed-nosem"]
    seeds: int = Field(2, ge=1, description="decision-point placements per junction")
    before_m: tuple[float, float] = Field((8.0, 18.0), description="range of distances before the junction centre")
    seed: int = 0
    # realism axes: each value is one more map condition beside the clean map (ground-truth poses, every scan,
    # the labels as simulated), varied alone; none by default (the sweep of Table VI)
    label_noise: list[float] = Field([], description="shares (0-1) of the map's class-boundary voxels whose class is "
                                     "flipped to a neighbour's")
    map_every: list[int] = Field([], description="maps registered from every n-th present scan only")
    map_poses: list[str] = Field([], description="maps registered with these pose sources instead of ground truth "
                                 "(kiss-icp); the car is localised in that map relative to its nearest scan")

    @field_validator("label_noise")
    @classmethod
    def _shares(cls, v):
        bad = [x for x in v if not 0.0 < x <= 1.0]
        if bad:
            raise ValueError(f"label noise shares must be in (0, 1], got {bad}")
        return v

    @field_validator("map_every")
    @classmethod
    def _every(cls, v):
        bad = [x for x in v if x < 2]
        if bad:
            raise ValueError(f"map_every values must be >= 2 (1 is the clean map), got {bad}")
        return v

    @field_validator("map_poses")
    @classmethod
    def _poses(cls, v):
        bad = [x for x in v if x not in ("kiss-icp", "semantickitti")]
        if bad:
            raise ValueError(f"map_poses must be kiss-icp or semantickitti (gt is the clean map), got {bad}")
        return v


@dataclass(frozen=True)
class MapCondition:
    """How the sweep's map is made: pose source, scan spacing and label noise (the default is the clean map)."""

    poses: str = "gt"
    every: int = 1
    label_noise: float = 0.0

    @property
    def is_clean(self) -> bool:
        return self == MapCondition()

    @property
    def name(self) -> str:
        if self.is_clean:
            return "clean map"
        parts = []
        if self.poses != "gt":
            parts.append(f"{self.poses} poses")
        if self.every != 1:
            parts.append(f"every {self.every} scans")
        if self.label_noise:
            parts.append(f"label noise {self.label_noise:g}")
        return ", ".join(parts)

    def as_dict(self) -> dict:
        return {"map_poses": self.poses, "map_every": self.every, "label_noise": self.label_noise}


def map_conditions(settings: SweepSettings) -> list[MapCondition]:
    """The clean map first, then one condition per realism-axis value."""
    out = [MapCondition()]
    out += [MapCondition(label_noise=float(x)) for x in settings.label_noise]
    out += [MapCondition(every=int(n)) for n in settings.map_every]
    out += [MapCondition(poses=p) for p in settings.map_poses]
    return list(dict.fromkeys(out))


@dataclass(frozen=True)
class DecisionPoint:
    seq: str
    route: str
    index: int  # waypoint index in the route
    token: str
    junction: int
    x: float
    y: float
    yaw: float
    before_m: float
    seed: int
    frame: int = -1  # the recorded frame the car is placed at


def decision_points(seq: str, ann, velo2world: np.ndarray, graph, settings: SweepSettings) -> list[DecisionPoint]:
    P = velo2world[:, :2, 3]
    yaw = np.arctan2(velo2world[:, 1, 0], velo2world[:, 0, 0])
    s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))]
    out = []
    for route in ann.routes:
        seg = slice(route.start_frame, route.end_frame + 1)
        for i, wp in enumerate(route.waypoints):
            if wp.token is None or wp.junction is None:
                continue
            J = graph.nodes[wp.junction].xy
            f = np.arange(route.start_frame, min(wp.frame, seg.stop))
            if len(f) == 0:
                continue
            fj = f[np.argmin(np.linalg.norm(P[f] - J, axis=1))]  # closest approach to the junction centre
            for k in range(settings.seeds):
                r = random.Random(zlib.crc32(f"{settings.seed}/{seq}/{route.id}/{i}/{k}".encode()))
                d = r.uniform(*settings.before_m)
                fi = int(np.searchsorted(s, s[fj] - d))
                fi = max(route.start_frame, min(fi, fj))
                out.append(DecisionPoint(seq, route.id, i, wp.token, wp.junction, float(P[fi, 0]), float(P[fi, 1]),
                                         float(yaw[fi]), round(float(s[fj] - s[fi]), 2), k, fi))
    return out


def perturbed(dp: DecisionPoint, angle_deg: float, lateral_m: float) -> tuple[float, float, float]:
    c, s = math.cos(dp.yaw), math.sin(dp.yaw)
    x = dp.x - s * lateral_m
    y = dp.y + c * lateral_m
    return x, y, dp.yaw + math.radians(angle_deg)


def evaluate_points(db, graph, predictor, points: list[DecisionPoint], settings: SweepSettings, model: str,
                    condition: MapCondition | None = None, to_map=None) -> list[dict]:
    """Judged rows of every perturbed pose of ``points``. ``to_map(pose, frame)`` turns a ground-truth pose into
    the pose the map is queried at (a map registered with other poses); the judgement stays in the true world."""
    from kitti_lang.truth.labels import LabelSettings, local_roads
    from kitti_lang.waypoint.metrics import judge_roads

    rows = []
    occ = predictor.input_kind != "semantic"
    extra = {} if condition is None or condition.is_clean else {"map": condition.name, **condition.as_dict()}
    label_settings = LabelSettings()
    for dp in points:
        # what waypoint.metrics.judge(graph, pose, ..., heading=dp.yaw) computes, with the road structure around
        # the pose (its position and dp.yaw: the same for every heading perturbation) computed once per position
        roads_at: dict[tuple[float, float], object] = {}
        for a in settings.angles:
            for sign in ((1,) if a == 0 else (1, -1)):
                for lat in settings.lateral:
                    pose = perturbed(dp, sign * a, lat)
                    q = pose if to_map is None else to_map(pose, dp.frame)
                    view = db.occupancy(*q, predictor.spec) if occ else db.bev(*q, predictor.spec)
                    pred = predictor.predict(view, dp.token)
                    roads = roads_at.get(pose[:2])
                    if roads is None:
                        roads = roads_at[pose[:2]] = local_roads(graph, pose[:2], dp.yaw, label_settings)
                    j = judge_roads(roads, pose, dp.token, pred.waypoint_ego, predictor.spec, label_settings)
                    if j is None:
                        continue
                    rows.append({"seq": dp.seq, "route": dp.route, "waypoint": dp.index, "token": dp.token,
                                 "junction": dp.junction, "before_m": dp.before_m, "placement": dp.seed, "model": model,
                                 "angle": a, "sign": sign, "lateral_m": lat, "correct": bool(j.correct),
                                 "decision": j.decision, "option": j.option, "pred_label": j.pred_label,
                                 "distance_m": round(j.distance_m, 3),
                                 "wp_x": round(float(pred.waypoint_ego[0]), 3), "wp_y": round(float(pred.waypoint_ego[1]), 3),
                                 **extra})
    return rows


def road_graph_for(seq_obj, info):
    """The twin road graph of a sequence (the twin itself when the data is synthetic)."""
    from kitti_lang.truth import load_road_graph

    if info.kind == "kitti":
        from kitti_lang.data.kitti import KittiSequence
        from kitti_lang.synth.build import ensure_twin

        seq_obj = KittiSequence(ensure_twin(seq_obj.seq), seq_obj.seq)
    return load_road_graph(seq_obj)


# what a sweep job imports (torch through the predictor): a Ray worker imports them while the driver prepares
SWEEP_MODULES = ("kitti_lang.eval.sweep", "kitti_lang.sources", "kitti_lang.synth.build", "kitti_lang.mapdb",
                 "kitti_lang.replay.annotations", "kitti_lang.truth", "kitti_lang.waypoint.nets", "kitti_lang.waypoint.predictor",
                 "kitti_lang.waypoint.metrics")


def sweep_job(job: tuple[str, str, dict, str | None, str | None]) -> tuple[list[dict], dict]:
    """One (sequence, model, settings, root, annotations): returns the judged rows (every map condition) and the
    data source description (with the annotations file used)."""
    seq, model, settings_json, root, annotations = job
    from kitti_lang.replay.annotations import load_annotations, resolve_annotations
    from kitti_lang.sources import open_sequence
    from kitti_lang.waypoint import WaypointPredictor

    settings = SweepSettings.model_validate(settings_json)
    sq, info = open_sequence(seq, root)
    graph = road_graph_for(sq, info)
    v2w = sq.velo2world("gt")
    predictor = WaypointPredictor.load(model)
    ann_file = resolve_annotations(sq.seq, annotations)
    points = decision_points(sq.seq, load_annotations(sq.seq, ann_file), v2w, graph, settings)
    rows = []
    for cond in map_conditions(settings):
        db, to_map = condition_map(sq, info, cond, settings.seed)
        rows += evaluate_points(db, graph, predictor, points, settings, model, cond, to_map)
    return rows, {**info.as_dict(), "annotations": ann_file.as_dict()}


def condition_map(sq, info, cond: MapCondition, seed: int = 0, progress=None):
    """``(MapDB, to_map)`` of a map condition: the database (built into the cache on first use) and the function
    taking a ground-truth pose at a frame to the pose the car has in that map (None: the same pose)."""
    from kitti_lang.mapdb import MapDB

    frames = None if cond.every == 1 else sq.frames[::cond.every]
    db = MapDB.for_sequence(sq, info, poses=cond.poses, frames=frames, progress=progress)
    if cond.label_noise:
        db = with_label_noise(db, cond.label_noise, seed)
    to_map = None
    if cond.poses != "gt":
        to_map = localiser(sq.velo2world("gt"), sq.velo2world(cond.poses), db.frames)
    return db, to_map


def localiser(gt: np.ndarray, est: np.ndarray, frames: np.ndarray):
    """``to_map(pose, frame)``: a ground-truth planar pose near ``frame`` in the frame of the estimated poses,
    through the nearest registered frame ``k``: ``est[k] @ inv(gt[k]) @ pose`` (the car knows where it is
    relative to the scan it last matched, and the map's drift up to that scan is the map's)."""
    from kitti_lang.frames import invert, se2_to_se3, se3_to_se2

    frames = np.asarray(frames, np.int64)
    corr = {}

    def to_map(pose, frame):
        k = int(frames[np.argmin(np.abs(frames - int(frame)))])
        C = corr.get(k)
        if C is None:
            C = corr[k] = est[k] @ invert(gt[k])
        T = se2_to_se3(*pose, z=float(gt[k][2, 3]))
        return se3_to_se2(C @ T)

    return to_map


def with_label_noise(db, share: float, seed: int = 0):
    """A copy of the map whose voxels at class boundaries take, with probability ``share``, the class of a
    neighbouring voxel of another BEV channel (4-neighbours at the same height), like SemanticKITTI's
    annotation errors at object and ground borders. Deterministic in (map, share, seed)."""
    from kitti_lang.data.labels import default_taxonomy

    xyz, cls, _ = db.points_world()
    cls = np.asarray(cls)
    vs = db.settings.voxel_size
    q = np.floor(np.asarray(xyz, np.float64) / vs).astype(np.int64) + (1 << 20)
    key = (q[:, 0] << 42) | (q[:, 1] << 21) | q[:, 2]
    order = np.argsort(key, kind="stable")
    ks = key[order]
    ch = default_taxonomy().class_to_channel_lut[cls]
    rng = np.random.default_rng([int(seed), int(round(share * 1e6)), len(cls)])
    pick = np.full(len(cls), -1, np.int64)  # the neighbour whose class a boundary voxel would take
    n_diff = np.zeros(len(cls), np.int64)
    for off in rng.permutation([1 << 42, -(1 << 42), 1 << 21, -(1 << 21)]):
        nk = key + off
        pos = np.minimum(np.searchsorted(ks, nk), len(ks) - 1)
        nb = order[pos]
        diff = (ks[pos] == nk) & (ch[nb] != ch)
        n_diff += diff
        # reservoir choice among the differing neighbours: each is kept with probability 1 / (its count)
        take = diff & (rng.random(len(cls)) * n_diff < 1.0)
        pick[take] = nb[take]
    boundary = pick >= 0
    flip = boundary & (rng.random(len(cls)) < share)
    new = cls.copy()
    new[flip] = cls[pick[flip]]
    note = (f"label noise {share:g} (seed {seed}): {int(flip.sum())} of {int(boundary.sum())} boundary voxels "
            f"({boundary.mean():.1%} of the map) flipped")
    return db.with_classes(new, note)


def condition_notes(settings: SweepSettings, root: str | None = None) -> dict[str, str]:
    """What each degraded map is, per sequence: the scans it holds, the flipped labels, the pose drift."""
    from kitti_lang.sources import open_sequence

    notes = {}
    for seq in settings.seqs:
        sq, info = open_sequence(seq, root)
        for cond in map_conditions(settings)[1:]:
            db, _ = condition_map(sq, info, cond, settings.seed)
            parts = [f"{len(db.frames)} scans ({info.kind})"]
            if cond.label_noise:
                parts.append(str(db.meta["classes_replaced"]))
            if cond.poses == "kiss-icp":
                from kitti_lang.data.poses import kiss_icp_poses

                _, rep = kiss_icp_poses(sq)
                if rep is not None:
                    parts.append(f"KISS-ICP over the present scans: ATE {rep.ate_rmse_m:.2f} m, drift "
                                 f"{rep.translation_pct:.1f} % / {rep.rotation_deg_per_100m:.2f} deg per 100 m over "
                                 f"{rep.path_length_m:.0f} m")
            notes[f"{seq}, {cond.name}"] = "; ".join(parts)
    return notes


def prepare(settings: SweepSettings, root: str | None, progress=None, annotations: str | None = None) -> None:
    """Build the worlds and databases once, before workers start (they would race on the cache).
    ``annotations``: --annotations FILE_OR_DIR, the same files the jobs read (checked here, before any work)."""
    from kitti_lang.sources import open_sequence

    from kitti_lang.replay.annotations import check_against_drive, load_annotations, resolve_annotations

    for seq in settings.seqs:  # annotations first: a bad file is refused before any world is built
        sq, info = open_sequence(seq, root, progress=progress)
        ref = resolve_annotations(sq.seq, annotations)
        check_against_drive(load_annotations(sq.seq, ref), ref.path, sq.velo2world("gt")[:, :2, 3])
    for seq in settings.seqs:
        sq, info = open_sequence(seq, root, progress=progress)
        road_graph_for(sq, info)
        for cond in map_conditions(settings):
            if not cond.label_noise:
                condition_map(sq, info, cond, settings.seed, progress)


def run_sweep(settings: SweepSettings, jobs: int = 1, root: str | None = None, progress=None,
              annotations: str | None = None, executor: str = "local", address: str | None = None):
    """All (sequence, model) jobs (``executor``/``address``: see :func:`kitti_lang.eval.parallel.run_jobs`);
    returns (DataFrame of judged rows, {seq: data source and annotations file}).
    ``annotations``: --annotations FILE_OR_DIR (see :func:`kitti_lang.replay.annotations.resolve_annotations`)."""
    import pandas as pd

    from kitti_lang.eval.parallel import run_jobs, session

    with session(executor, jobs, address, warm=SWEEP_MODULES):  # Ray starts while the inputs are prepared
        prepare(settings, root, progress, annotations)
        work = [(seq, m, settings.model_dump(mode="json"), root, annotations) for seq in settings.seqs
                for m in settings.models]
        results = run_jobs(sweep_job, work, n_jobs=jobs, progress=progress, what="sweep (sequence x model)",
                           executor=executor, address=address)
    rows, sources = [], {}
    for (seq, *_), (r, src) in zip(work, results):
        rows.extend(r)
        sources[seq] = src
    return pd.DataFrame(rows), sources


def summarise(df) -> "pd.DataFrame":
    """Accuracy (%) with Wilson 95 % CI per model and angle (both signs, all offsets and placements), and per
    realism profile when the rows carry one (``sweep --profiles``)."""
    import pandas as pd

    from kitti_lang.eval.stats import wilson_interval

    prof = ["profile"] if "profile" in df.columns else []
    out = []
    for keys, g in df.assign(lat_all="all").groupby([*prof, "model", "lat_all", "angle"]):
        k, n = int(g["correct"].sum()), len(g)
        lo, hi = wilson_interval(k, n)
        out.append({**dict(zip(prof, keys[:len(prof)])), "model": keys[-3], "angle": keys[-1], "n": n, "correct": k,
                    "acc": 100 * k / n, "lo": 100 * lo, "hi": 100 * hi})
    for keys, g in df.groupby([*prof, "model", "lateral_m", "angle"]):
        k, n = int(g["correct"].sum()), len(g)
        lo, hi = wilson_interval(k, n)
        out.append({**dict(zip(prof, keys[:len(prof)])), "model": keys[-3], "angle": keys[-1], "lateral_m": keys[-2],
                    "n": n, "correct": k, "acc": 100 * k / n, "lo": 100 * lo, "hi": 100 * hi})
    return pd.DataFrame(out)


def split_conditions(df):
    """(rows of the clean map, rows of the other map conditions or None): the clean rows are exactly those of a
    sweep without realism axes (same columns, same values)."""
    if "map" not in df.columns:
        return df, None
    clean = df[df["map"].isna()].drop(columns=["map", "map_poses", "map_every", "label_noise"])
    return clean.reset_index(drop=True), df[df["map"].notna()].reset_index(drop=True)


def summarise_conditions(clean, axes) -> "pd.DataFrame":
    """Accuracy (%) with Wilson 95 % CI per map condition, model and angle (the clean map first)."""
    import pandas as pd

    from kitti_lang.eval.stats import wilson_interval

    out = []
    parts = [("clean map", clean)] + ([(m, g) for m, g in axes.groupby("map", sort=False)] if axes is not None else [])
    for name, d in parts:
        for (model, angle), g in d.groupby(["model", "angle"]):
            k, n = int(g["correct"].sum()), len(g)
            lo, hi = wilson_interval(k, n)
            out.append({"map": name, "model": model, "angle": angle, "n": n, "correct": k, "acc": 100 * k / n,
                        "lo": 100 * lo, "hi": 100 * hi})
    return pd.DataFrame(out)
