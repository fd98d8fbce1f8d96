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

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

PAPER_TABLE_VI = {0: 100.0, 10: 95.8, 20: 93.3, 30: 88.3, 40: 85.0, 50: 79.1, 60: 79.1}


class SweepSettings(BaseModel):
    model_config = ConfigDict(extra="forbid")

    seqs: list[str] = ["00", "01", "02", "03"]
    angles: list[float] = [0, 10, 20, 30, 40, 50, 60]
    lateral: list[float] = Field([0.0, -1.5, 1.5], description="sideways offsets (m, + = left)")
    models: list[str] = ["cnn-d", "ed", "ed-nosem"]
    seeds: int = Field(2, ge=1, description="decision-point placements per junction")
    before_m: tuple[float, float] = Field((8.0, 18.0), description="range of distances before the junction centre")
    seed: int = 0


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
                                         float(yaw[fi]), round(float(s[fj] - s[fi]), 2), k))
    return out


def perturbed(dp: DecisionPoint, angle_deg: float, lateral_m: float) -> tuple[float, float, float]:
    c, s = math.cos(dp.yaw), math.sin(dp.yaw)
    x = dp.x - s * lateral_m
    y = dp.y + c * lateral_m
    return x, y, dp.yaw + math.radians(angle_deg)


def evaluate_points(db, graph, predictor, points: list[DecisionPoint], settings: SweepSettings, model: str) -> list[dict]:
    from kitti_lang.waypoint.metrics import judge

    rows = []
    occ = predictor.input_kind != "semantic"
    for dp in points:
        for a in settings.angles:
            for sign in ((1,) if a == 0 else (1, -1)):
                for lat in settings.lateral:
                    pose = perturbed(dp, sign * a, lat)
                    view = db.occupancy(*pose, predictor.spec) if occ else db.bev(*pose, predictor.spec)
                    pred = predictor.predict(view, dp.token)
                    j = judge(graph, pose, dp.token, pred.waypoint_ego, heading=dp.yaw, spec=predictor.spec)
                    if j is None:
                        continue
                    rows.append({"seq": dp.seq, "route": dp.route, "waypoint": dp.index, "token": dp.token,
                                 "junction": dp.junction, "before_m": dp.before_m, "placement": dp.seed, "model": model,
                                 "angle": a, "sign": sign, "lateral_m": lat, "correct": bool(j.correct),
                                 "decision": j.decision, "option": j.option, "pred_label": j.pred_label,
                                 "distance_m": round(j.distance_m, 3),
                                 "wp_x": round(float(pred.waypoint_ego[0]), 3), "wp_y": round(float(pred.waypoint_ego[1]), 3)})
    return rows


def road_graph_for(seq_obj, info):
    """The twin road graph of a sequence (the twin itself when the data is synthetic)."""
    from kitti_lang.synth.roadgraph import RoadGraph

    root = seq_obj.root
    if info.kind == "kitti":
        from kitti_lang.synth.build import ensure_twin

        root = ensure_twin(seq_obj.seq)
    return RoadGraph.load(root / "sequences" / seq_obj.seq / "roadgraph.json")


def sweep_job(job: tuple[str, str, dict, str | None]) -> tuple[list[dict], dict]:
    """One (sequence, model): returns the judged rows and the data source description."""
    seq, model, settings_json, root = job
    from kitti_lang.mapdb import MapDB
    from kitti_lang.replay.annotations import load_annotations
    from kitti_lang.sources import open_sequence
    from kitti_lang.waypoint import WaypointPredictor

    settings = SweepSettings.model_validate(settings_json)
    sq, info = open_sequence(seq, root)
    graph = road_graph_for(sq, info)
    v2w = sq.velo2world("gt")
    db = MapDB.for_sequence(sq, info, poses="gt")
    predictor = WaypointPredictor.load(model)
    points = decision_points(sq.seq, load_annotations(sq.seq), v2w, graph, settings)
    return evaluate_points(db, graph, predictor, points, settings, model), info.as_dict()


def prepare(settings: SweepSettings, root: str | None, progress=None) -> None:
    """Build the worlds and databases once, before workers start (they would race on the cache)."""
    from kitti_lang.mapdb import MapDB
    from kitti_lang.sources import open_sequence

    for seq in settings.seqs:
        sq, info = open_sequence(seq, root, progress=progress)
        road_graph_for(sq, info)
        MapDB.for_sequence(sq, info, poses="gt", progress=progress)


def run_sweep(settings: SweepSettings, jobs: int = 1, root: str | None = None, progress=None, executor: str = "local",
              address: str | None = None):
    """All (sequence, model) jobs (``executor``/``address``: see :func:`kitti_lang.eval.parallel.run_jobs`);
    returns (DataFrame of judged rows, {seq: data source})."""
    import pandas as pd

    from kitti_lang.eval.parallel import run_jobs

    prepare(settings, root, progress)
    work = [(seq, m, settings.model_dump(mode="json"), root) for seq in settings.seqs for m in settings.models]
    results = run_jobs(sweep_job, work, n_jobs=jobs, progress=progress, what="sweep (sequence x model)",
                       executor=executor, address=address)
    rows, sources = [], {}
    for (seq, _, _, _), (r, src) in zip(work, results):
        rows.extend(r)
        sources[seq] = src
    return pd.DataFrame(rows), sources


def summarise(df) -> "pd.DataFrame":
    """Accuracy (%) with Wilson 95 % CI per model and angle (both signs, all offsets and placements)."""
    import pandas as pd

    from kitti_lang.eval.stats import wilson_interval

    out = []
    for (model, lat_all, angle), g in df.assign(lat_all="all").groupby(["model", "lat_all", "angle"]):
        k, n = int(g["correct"].sum()), len(g)
        lo, hi = wilson_interval(k, n)
        out.append({"model": model, "angle": angle, "n": n, "correct": k, "acc": 100 * k / n,
                    "lo": 100 * lo, "hi": 100 * hi})
    for (model, lat, angle), g in df.groupby(["model", "lateral_m", "angle"]):
        k, n = int(g["correct"].sum()), len(g)
        lo, hi = wilson_interval(k, n)
        out.append({"model": model, "angle": angle, "lateral_m": lat, "n": n, "correct": k, "acc": 100 * k / n,
                    "lo": 100 * lo, "hi": 100 * hi})
    return pd.DataFrame(out)
