"""`kitti-lang replay`: set up a sequence (real KITTI or its twin), its map database, the networks, and run
routes closed-loop; write results that record how they were made."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from kitti_lang.errors import KittiLangError
from kitti_lang.provenance import git_commit, versions
from kitti_lang.replay.annotations import Route, load_annotations
from kitti_lang.replay.loop import EpisodeResult, ReplaySettings, RouteTask, run_episode


@dataclass(frozen=True)
class ReplayRequest:
    seq: str
    root: str | None = None
    route: str | None = None
    all_routes: bool = False
    instruction: str | None = None
    start_frame: int | None = None
    end_frame: int | None = None
    model: str = "cnn-d"
    poses: str = "gt"
    rerun: str | None = None
    out: str | None = None


def task_from_route(route: Route, velo2world: np.ndarray) -> RouteTask:
    """Ground truth from the pose source the map was built with (frames index the sequence)."""
    P = velo2world[:, :2, 3]
    T0 = velo2world[route.start_frame]
    start = (float(T0[0, 3]), float(T0[1, 3]), float(np.arctan2(T0[1, 0], T0[0, 0])))
    wps = np.array([P[w.frame] for w in route.waypoints])
    return RouteTask(route.id, route.instruction, list(route.encoding), start, P[route.start_frame:route.end_frame + 1],
                     wps, [w.token for w in route.waypoints])


def out_dir(base: str | None, seq: str) -> Path:
    root = Path(base) if base else Path("outputs") / "replay"
    d = root / f"{seq}-{time.strftime('%Y%m%d-%H%M%S')}"
    i = 1
    while d.exists():
        d = root / f"{seq}-{time.strftime('%Y%m%d-%H%M%S')}-{i}"
        i += 1
    d.mkdir(parents=True)
    latest = root / "latest"
    try:
        if latest.is_symlink() or latest.exists():
            latest.unlink()
        latest.symlink_to(d.name)
    except OSError:
        pass
    return d


def replay(req: ReplayRequest, settings: ReplaySettings | None = None, progress=None, say=print) -> tuple[Path, list[EpisodeResult]]:
    from kitti_lang.mapdb import MapDB
    from kitti_lang.sources import open_sequence
    from kitti_lang.waypoint import WaypointPredictor

    settings = settings or ReplaySettings()
    seq, info = open_sequence(req.seq, req.root, progress=progress)
    say(info.describe())
    v2w = seq.velo2world(req.poses)
    db = MapDB.for_sequence(seq, info, poses=req.poses, progress=progress)
    predictor = WaypointPredictor.load(req.model)
    from kitti_lang.language.encode import NaturalLanguageEncoder

    enc = NaturalLanguageEncoder.load()  # the loop starts from words: the NLE gives the tokens

    if req.instruction is not None:
        if req.start_frame is None or req.end_frame is None:
            raise KittiLangError("--instruction needs --start-frame and --end-frame (the drive it should follow, for judging)")
        tokens = list(enc.encode(req.instruction))
        P = v2w[:, :2, 3]
        T0 = v2w[req.start_frame]
        task = RouteTask("custom", req.instruction, tokens, (float(T0[0, 3]), float(T0[1, 3]), float(np.arctan2(T0[1, 0], T0[0, 0]))),
                         P[req.start_frame:req.end_frame + 1], P[[req.end_frame]], [None])
        tasks = [task]
    else:
        ann = load_annotations(seq.seq)
        routes = [ann.route(req.route)] if req.route and not req.all_routes else ann.routes
        tasks = []
        for r in routes:
            t = task_from_route(r, v2w)
            tasks.append(RouteTask(t.route_id, t.instruction, list(enc.encode(r.instruction)), t.start, t.gt_route_xy,
                                   t.gt_waypoints_xy, t.gt_tokens))

    # issue 19 (nle branch): per route, the NLE's and the rule parser's encodings and whether they disagree
    nle_check = {t.route_id: enc.encode_many([t.instruction])[0].as_json() for t in tasks}
    out = out_dir(req.out, seq.seq)
    logger = None
    if req.rerun:
        from kitti_lang.viz import RerunLogger

        logger = RerunLogger(Path(req.rerun), app_id="kitti-lang-replay", recording_id=f"replay-{seq.seq}",
                             spec=predictor.spec)
        xyz, cls, _ = db.points_world()
        logger.log_map(np.asarray(xyz), np.asarray(cls))
    results = []
    offset = 0
    for i, task in enumerate(tasks):
        if logger is not None:
            logger.log_route(task.gt_route_xy, task.route_id)
        res = run_episode(db, predictor, task, settings, logger=logger, step_offset=offset)
        offset += res.steps + 10
        results.append(res)
        if progress:
            progress(i + 1, len(tasks), "routes")
    if logger is not None:
        from kitti_lang.viz import verify_recording

        logger.close()
        verify_recording(Path(req.rerun))  # `rerun rrd verify`; raises with its output on failure
    write_outputs(out, req, settings, info, results)
    (out / "nle.json").write_text(json.dumps(nle_check, indent=2))  # issue 19: the disagreement flags
    return out, results


def write_outputs(out: Path, req: ReplayRequest, settings: ReplaySettings, info, results: list[EpisodeResult]) -> None:
    import pandas as pd

    from kitti_lang.waypoint.checkpoint import default_dir

    pd.DataFrame([r.row() for r in results]).to_csv(out / "results.csv", index=False)  # tokens = NLE output
    recs = []
    for r in results:
        for rec in r.records:
            recs.append({"route": r.route_id, **rec})
    pd.DataFrame(recs).to_csv(out / "steps.csv", index=False)
    for r in results:
        np.savetxt(out / f"trajectory_{r.route_id}.csv", r.trajectory, delimiter=",", header="x,y,yaw", comments="", fmt="%.4f")
    summary = {
        "command": "kitti-lang replay " + " ".join(f"--{k.replace('_', '-')} {v}" for k, v in req.__dict__.items() if v not in (None, False)),
        "request": req.__dict__, "settings": settings.model_dump(mode="json"), "seed": settings.seed,
        "data_source": info.as_dict(), "versions": versions(), "git": git_commit(),
        "wgn_checkpoint": str(default_dir(req.model)),
        "results": [r.row() for r in results],
        "success_rate": (sum(r.success for r in results) / len(results)) if results else None,
        "pointer_events": {r.route_id: r.pointer_events for r in results},
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=str))
