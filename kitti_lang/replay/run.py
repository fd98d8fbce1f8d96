"""`kitti-lang replay`: set up a sequence (real KITTI or its twin), its map database, the networks, and run
routes closed-loop; write results that record how they were made."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from datetime import datetime, UTC
from pathlib import Path

import numpy as np

from kitti_lang.errors import KittiLangError
from kitti_lang.provenance import git_commit, versions
from kitti_lang.replay.annotations import AnnotationsFile, Route, check_against_drive, load_annotations, resolve_annotations
from kitti_lang.replay.loop import EpisodeResult, ReplaySettings, RouteTask, run_episode


@dataclass(frozen=True)
class ReplayRequest:
    seq: str
    root: str | None = None
    route: str | None = None
    all_routes: bool = False
    annotations: str | None = None  # --annotations FILE_OR_DIR (see replay.annotations.resolve_annotations)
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


MAX_INSTRUCTION_CHARS = 2000


def out_dir(base: str | None, seq: str) -> Path:
    """A new run folder ``BASE/NN-<time>`` (BASE checked writable); ``latest`` moves only when the run
    completes (:func:`mark_latest`)."""
    from kitti_lang.safeio import check_output_dir

    root = check_output_dir(Path(base) if base else Path("outputs") / "replay", "--out")
    d = root / f"{seq}-{time.strftime('%Y%m%d-%H%M%S')}"
    i = 1
    while d.exists():
        d = root / f"{seq}-{time.strftime('%Y%m%d-%H%M%S')}-{i}"
        i += 1
    d.mkdir(parents=True)
    return d


def mark_latest(d: Path) -> None:
    """Point ``latest`` beside ``d`` at it (a complete run)."""
    latest = d.parent / "latest"
    try:
        tmp = d.parent / f".latest-{d.name}.tmp"
        if tmp.is_symlink() or tmp.exists():
            tmp.unlink()
        tmp.symlink_to(d.name)
        if latest.exists() and not latest.is_symlink():
            tmp.unlink()  # a real file or folder named latest is the user's: leave it
            return
        tmp.replace(latest)
    except OSError:
        pass


MAP_REACH_M = 30.0


def _outside_map(db, tasks) -> dict[str, str]:
    """Routes whose start or end is farther than MAP_REACH_M from every registered scan (a partial download:
    the map is empty there, and the planner can only report 'no plan')."""
    try:
        frames = np.asarray(db.frames)
        reg = np.array([db.frame_pose2d(int(f))[:2] for f in frames])
    except (AttributeError, KittiLangError, TypeError):
        return {}
    if not len(reg):
        return {}
    out = {}
    for t in tasks:
        for what, xy in (("start", t.start[:2]), ("end", t.gt_route_xy[-1])):
            d = float(np.min(np.hypot(reg[:, 0] - xy[0], reg[:, 1] - xy[1])))
            if d > MAP_REACH_M:
                out[t.route_id] = (f"its {what} is {d:.0f} m from the nearest registered scan: the map is empty there "
                                   f"(scans of frames {int(frames.min())}..{int(frames.max())} are mapped)")
                break
    return out


def check_request(req: ReplayRequest) -> None:
    """Contradictory or out-of-range options, refused before any work."""
    if req.instruction is not None:
        if req.route or req.all_routes:
            raise KittiLangError("--instruction drives your own instruction; it cannot be combined with "
                                 f"{'--route' if req.route else '--all'} (annotated routes)")
        if not req.instruction.strip():
            raise KittiLangError("--instruction is empty")
        if len(req.instruction) > MAX_INSTRUCTION_CHARS:
            raise KittiLangError(f"--instruction is {len(req.instruction):,} characters long; at most "
                                 f"{MAX_INSTRUCTION_CHARS:,} are accepted (one drive's instruction)")
        if req.start_frame is None or req.end_frame is None:
            raise KittiLangError("--instruction needs --start-frame and --end-frame (the drive it should follow, for judging)")
        if req.start_frame < 0 or req.end_frame < 0:
            raise KittiLangError(f"--start-frame {req.start_frame} / --end-frame {req.end_frame}: frames are >= 0")
        if req.end_frame <= req.start_frame:
            raise KittiLangError(f"--end-frame {req.end_frame} must be after --start-frame {req.start_frame}")
    else:
        if req.start_frame is not None or req.end_frame is not None:
            raise KittiLangError("--start-frame/--end-frame only apply with --instruction (annotated routes have their own)")
        if req.route and req.all_routes:
            raise KittiLangError(f"give either --route {req.route} or --all, not both")
    if req.rerun:
        from kitti_lang.safeio import check_output_file

        check_output_file(req.rerun, "--rerun", (".rrd",))


def replay(req: ReplayRequest, settings: ReplaySettings | None = None, progress=None,
           say=None) -> tuple[Path, list[EpisodeResult]]:
    """Drive the routes of ``req`` and write their outputs into a new run folder; returns it and the results.
    ``say(line)`` receives what a user should read (the data source, the annotations, warnings); None: nothing."""
    from kitti_lang.language.encode import NaturalLanguageEncoder
    from kitti_lang.mapdb import MapDB
    from kitti_lang.sources import open_sequence
    from kitti_lang.waypoint import WaypointPredictor

    say = say or (lambda line: None)
    settings = settings or ReplaySettings()
    started = utc_now()
    check_request(req)
    if req.out is not None:
        from kitti_lang.safeio import check_output_dir

        check_output_dir(req.out, "--out")  # before any work
    seq, info = open_sequence(req.seq, req.root, progress=progress)
    say(info.describe())
    v2w = seq.velo2world(req.poses)
    if req.instruction is not None and req.end_frame >= len(v2w):
        raise KittiLangError(f"--end-frame {req.end_frame} is beyond the {len(v2w)} frames of sequence {seq.seq} "
                             f"(0..{len(v2w) - 1})")
    ann_file, ann = _annotations(req, seq, say) if req.instruction is None else (None, None)
    db = MapDB.for_sequence(seq, info, poses=req.poses, progress=progress)
    predictor = WaypointPredictor.load(req.model)
    enc = NaturalLanguageEncoder.load()  # the loop starts from words: the NLE gives the tokens
    tasks = _tasks(req, ann, v2w, enc)
    uncovered = _outside_map(db, tasks)
    for tid, why in uncovered.items():
        say(f"warning: route {tid}: {why}")
    if tasks and len(uncovered) == len(tasks):
        raise KittiLangError(f"sequence {seq.seq}: every route lies outside the map database ({next(iter(uncovered.values()))}); "
                             "nothing to drive")
    nle_check = {t.route_id: enc.encode_many([t.instruction])[0].as_json() for t in tasks}  # NLE vs rule parser per route
    out = out_dir(req.out, seq.seq)
    logger = None
    results = []
    try:  # from the run folder's creation on, an interruption leaves a summary saying what was done
        if req.rerun:  # writing the map into the recording takes seconds
            logger = _rerun_logger(req, seq.seq, predictor, db, tasks)
        _drive(db, predictor, tasks, settings, logger, uncovered, results, progress)
        if logger is not None:
            from kitti_lang.viz import verify_recording

            logger.close()
            verify_recording(Path(req.rerun))  # `rerun rrd verify`; raises with its output on failure
    except BaseException as e:  # Ctrl-C or a failure: keep the finished routes, mark the run partial
        why = "interrupted" if isinstance(e, KeyboardInterrupt) else f"{e.__class__.__name__}: {e}"
        write_outputs(out, req, settings, info, results, ann_file, started_utc=started,
                      status=f"partial ({len(results)} of {len(tasks)} routes; {why})")
        say(f"run partial: {len(results)} of {len(tasks)} routes finished and kept in {out} "
            f"(summary.json status: partial; 'latest' not moved)")
        raise
    write_outputs(out, req, settings, info, results, ann_file, started_utc=started)
    (out / "nle.json").write_text(json.dumps(nle_check, indent=2))  # per route: NLE and rule-parser encodings, disagreement
    mark_latest(out)
    return out, results


def _annotations(req: ReplayRequest, seq, say) -> tuple[AnnotationsFile, object]:
    """The route annotations of the sequence, checked before the map and networks load."""
    ann_file = resolve_annotations(seq.seq, req.annotations)
    say(ann_file.describe())
    ann = load_annotations(seq.seq, ann_file)
    check_against_drive(ann, ann_file.path, seq.velo2world("gt")[:, :2, 3])
    if req.route and not req.all_routes:
        ann.route(req.route)  # an unknown id is refused now, not after loading everything
    for line in not_drivable_here(ann, seq, None if req.all_routes else req.route):
        say(f"warning: {line}")
    return ann_file, ann


def not_drivable_here(ann, seq, route: str | None = None) -> list[str]:
    """Problems of the annotated routes (all, or ``route``) in *this* world: a built-in twin's own road graph
    (:func:`kitti_lang.replay.drivable.check_route`), so a twin whose junctions differ from those the annotations
    were written against (another realism profile, another generator) says so before the replay, instead of
    failing the route as a wrong turn. Answer key only, like the annotations; nothing reaches the loop. Real
    KITTI has no road graph: nothing to check."""
    from kitti_lang.errors import DataError
    from kitti_lang.replay.drivable import check_route
    from kitti_lang.truth import load_road_graph

    try:
        graph = load_road_graph(seq)
    except (DataError, FileNotFoundError, OSError):
        return []
    xy = seq.velo2world("gt")[:, :2, 3]
    out = []
    for r in ann.routes:
        if route is not None and r.id != route:
            continue
        out.extend(f"route {p} (in this world's road graph: not drivable as written here)" for p in check_route(r, xy, graph))
    return out


def _tasks(req: ReplayRequest, ann, v2w: np.ndarray, enc) -> list[RouteTask]:
    """The episodes to drive: ``--instruction`` from its start to its end frame, or the annotated routes (all, or
    ``--route``), each with the tokens the NLE gives for its instruction."""
    if req.instruction is not None:
        if req.start_frame is None or req.end_frame is None:
            raise KittiLangError("--instruction needs --start-frame and --end-frame (the drive it should follow, for judging)")
        tokens = list(enc.encode(req.instruction))
        P = v2w[:, :2, 3]
        T0 = v2w[req.start_frame]
        return [RouteTask("custom", req.instruction, tokens, (float(T0[0, 3]), float(T0[1, 3]), float(np.arctan2(T0[1, 0], T0[0, 0]))),
                          P[req.start_frame:req.end_frame + 1], P[[req.end_frame]], [None])]
    routes = [ann.route(req.route)] if req.route and not req.all_routes else ann.routes
    tasks = []
    for r in routes:
        t = task_from_route(r, v2w)
        tasks.append(RouteTask(t.route_id, t.instruction, list(enc.encode(r.instruction)), t.start, t.gt_route_xy,
                               t.gt_waypoints_xy, t.gt_tokens))
    return tasks


def _rerun_logger(req: ReplayRequest, seq: str, predictor, db, tasks: list[RouteTask]):
    """The recording's logger with the map and every route's ground truth logged (dimmed until it runs)."""
    from kitti_lang.viz import RerunLogger

    logger = RerunLogger(Path(req.rerun), app_id="kitti-lang-replay", recording_id=f"replay-{seq}", spec=predictor.spec)
    xyz, cls, _ = db.points_world()
    logger.log_map(np.asarray(xyz), np.asarray(cls))
    for task in tasks:
        logger.log_route(task.gt_route_xy, task.route_id, task.gt_waypoints_xy)
    return logger


def _drive(db, predictor, tasks: list[RouteTask], settings: ReplaySettings, logger, uncovered: dict, results: list,
           progress=None) -> None:
    """Run the episodes one after another, appending each result to ``results`` as it finishes (so a failure or
    Ctrl-C keeps the finished ones); the routes follow each other on one step timeline, without gaps."""
    offset = 0
    for i, task in enumerate(tasks):
        res = run_episode(db, predictor, task, settings, logger=logger, step_offset=offset)
        if task.route_id in uncovered and not res.success:
            res.failure = f"{res.failure} ({uncovered[task.route_id]})"
        offset += res.steps
        results.append(res)
        if progress:
            progress(i + 1, len(tasks), "routes")


# steps.csv: these columns first, in this order (the rest follow as the loop wrote them); the README documents
# every column
STEP_COLUMNS = ("route", "step", "route_step", "x_world_m", "y_world_m", "yaw_world_rad", "token", "tokens_consumed",
                "wp_x_ego_m", "wp_y_ego_m", "plan_status", "plan_reason", "plan_len_m", "gt_waypoints_passed",
                "dist_to_route_m", "failure", "pointer_event")
RESULT_COLUMNS = ("route", "instruction", "tokens", "gt_tokens", "success", "failure", "steps", "distance_m",
                  "waypoints", "tokens_consumed", "tokens_left", "first_step", "last_step")


def result_rows(results: list[EpisodeResult]) -> list[dict]:
    """One results.csv row per route: ``EpisodeResult.row()`` plus ``tokens_left`` (tokens the pointer had not
    consumed when the episode ended; a success can leave some, see the README) and the route's first and last
    global step (the recording's ``step`` timeline)."""
    rows = []
    for r in results:
        row = r.row()
        row["tokens_left"] = len(r.tokens) - r.tokens_consumed
        row["first_step"] = r.records[0]["step"] if r.records else None
        row["last_step"] = r.records[-1]["step"] if r.records else None
        rows.append({k: row[k] for k in RESULT_COLUMNS} | {k: v for k, v in row.items() if k not in RESULT_COLUMNS})
    return rows


def write_outputs(out: Path, req: ReplayRequest, settings: ReplaySettings, info, results: list[EpisodeResult],
                  annotations: AnnotationsFile | None = None, status: str = "complete",
                  started_utc: str | None = None) -> None:
    import pandas as pd

    from kitti_lang.waypoint.checkpoint import default_dir

    rows = result_rows(results)
    pd.DataFrame(rows).to_csv(out / "results.csv", index=False)  # tokens = NLE output
    recs = [{"route": r.route_id, **rec} for r in results for rec in r.records]
    steps = pd.DataFrame(recs)
    if len(steps):
        steps = steps[[c for c in STEP_COLUMNS if c in steps] + [c for c in steps if c not in STEP_COLUMNS]]
    steps.to_csv(out / "steps.csv", index=False)
    for r in results:
        np.savetxt(out / f"trajectory_{r.route_id}.csv", r.trajectory, delimiter=",",
                   header="x_world_m,y_world_m,yaw_world_rad", comments="", fmt="%.4f")
    summary = {
        "command": "kitti-lang replay " + " ".join(f"--{k.replace('_', '-')} {v}" for k, v in req.__dict__.items() if v not in (None, False)),
        "started_utc": started_utc, "finished_utc": utc_now(),
        "request": req.__dict__, "settings": settings.model_dump(mode="json"), "seed": settings.seed,
        "data_source": info.as_dict(), "versions": versions(), "git": git_commit(),
        "wgn_checkpoint": str(default_dir(req.model)),
        "annotations": annotations.as_dict() if annotations else None,  # None: --instruction, no annotated route
        "recording": str(Path(req.rerun).resolve()) if req.rerun else None,
        "results": rows,
        "success_rate": (sum(r.success for r in results) / len(results)) if results else None,
        "pointer_events": {r.route_id: r.pointer_events for r in results},
        "status": status,
    }
    from kitti_lang.safeio import atomic_write_text

    atomic_write_text(out / "summary.json", json.dumps(summary, indent=2, default=str))  # written last


def utc_now() -> str:
    """The current time, UTC, ISO 8601 to the second (``2026-12-17T07:21:35+00:00``)."""
    return datetime.now(UTC).replace(microsecond=0).isoformat()
