"""Choosing the replay's pointer / waypoint settings on validation worlds only: ``kitti-lang select-replay``.

Several settings of the replay loop were tuned route by route on failures, some of them in the test twins'
annotated routes (git log: ``branch_min_steps`` on 02-r01 and 02-r06, CNN-D road snapping on the Table VI sweep's
00-r06). This module re-decides them on the validation worlds: every annotated route of the validation twins
(04, 08, 09, 10) and benchmark routes in the towns of the validation seeds are driven closed-loop with the current
settings and with each alternative of :data:`VARIANTS` (each one undoes or halves one of those choices), and the
variant with the most successful episodes is chosen (ties: the current settings, then the simpler variant: the
order of :data:`VARIANTS`). Test worlds are refused (:func:`kitti_lang.config.refuse_test_worlds`).
"""

from __future__ import annotations

import math
import time
import zlib
from functools import lru_cache

import numpy as np

from kitti_lang.config import refuse_test_worlds
from kitti_lang.errors import ConfigError
from kitti_lang.replay.loop import ReplaySettings

#: name -> (what it is, overrides of ReplaySettings (nested dicts), road snapping of CNN-D on/off)
VARIANTS: dict[str, tuple[str, dict, bool]] = {
    "current": ("the settings in the code today", {}, True),
    "branch-steps-1": ("a branch is offered on a single sighting (branch_min_steps 1, before c033f44, which was "
                       "tuned on test routes 02-r01 / 02-r06)", {"pointer": {"branch_min_steps": 1}}, True),
    "branch-steps-2": ("branch_min_steps 2 (half way)", {"pointer": {"branch_min_steps": 2}}, True),
    "no-snap": ("CNN-D's own mean, no road snapping (snapping was chosen on the Table VI sweep of test twin 00)",
                {}, False),
    "hold-10": ("hold the lane only until the perceived junction centre is 10 m ahead (hold_m 10, before the "
                "select-replay of issue 13 chose 7 on the validation worlds under clean and kitti)", {"hold_m": 10.0}, True),
}

SELECT_CRITERION = ("most successful episodes over all selection worlds; ties: the current settings, then the "
                    "earlier variant in VARIANTS")


def check_worlds(worlds, what: str = "--worlds") -> None:
    refuse_test_worlds(worlds, what, "pointer / replay settings selection (select-replay)")


def variant_settings(name: str, base: ReplaySettings | None = None) -> tuple[ReplaySettings, bool]:
    if name not in VARIANTS:
        raise ConfigError(f"--variants: unknown variant {name!r}; variants: {', '.join(VARIANTS)}")
    _, over, snap = VARIANTS[name]
    base = base or ReplaySettings()
    d = base.model_dump(mode="json")
    for k, v in over.items():
        if isinstance(v, dict):
            d[k] = {**d[k], **v}
        else:
            d[k] = v
    return ReplaySettings.model_validate(d), snap


def _world(name: str):
    """(sequence, source, MapDB) of a world (``NAME`` or ``NAME@PROFILE``; without a profile: the active realism
    profile), cached per worker process."""
    from kitti_lang.config import split_world
    from kitti_lang.synth.profiles import resolve_profile_name

    base, prof = split_world(name)
    return _world_under(base, prof or resolve_profile_name())


@lru_cache(maxsize=4)
def _world_under(name: str, profile: str):
    from kitti_lang.mapdb import MapDB
    from kitti_lang.sources import open_sequence

    sq, info = open_sequence(name, profile=profile)
    return sq, info, MapDB.for_sequence(sq, info, poses="gt")


def prebuild(worlds, progress=None) -> None:
    """Build (or find in the cache) each world and its map database in this process: worker processes of
    :func:`run_jobs` cannot start the twin build's own scan workers."""
    from kitti_lang.mapdb import MapDB
    from kitti_lang.sources import open_sequence

    from kitti_lang.config import split_world

    for w in worlds:
        base, prof = split_world(w)
        sq, info = open_sequence(base, progress=progress, profile=prof)
        MapDB.for_sequence(sq, info, poses="gt", progress=progress)


@lru_cache(maxsize=4)
def _predictor(model: str, snap: bool):
    from kitti_lang.waypoint import WaypointPredictor
    from kitti_lang.waypoint.snap import SnapSettings

    p = WaypointPredictor.load(model)
    if not snap:
        p.snap = SnapSettings(enabled=False)
    return p


@lru_cache(maxsize=1)
def _encoder():
    from kitti_lang.language import NaturalLanguageEncoder

    return NaturalLanguageEncoder.load()


def world_tasks(name: str, town_counts: dict[int, int], route_seed: int = 0) -> list[tuple[dict, list]]:
    """(route JSON, drive xy) of the routes driven in world ``name`` (``NAME`` or ``NAME@PROFILE``): a KITTI id's
    annotated routes, or the benchmark's routes in a town (``town_counts`` routes per number of turns), drawn from
    the town's road graph under that profile."""
    from kitti_lang.config import load_sequences, split_world

    base, prof = split_world(name)
    if base in load_sequences().kitti:
        from kitti_lang.replay.annotations import load_annotations

        return [(r.model_dump(mode="json"), None) for r in load_annotations(base).routes]
    from kitti_lang.eval.routes import town_routes
    from kitti_lang.sources import open_sequence
    from kitti_lang.truth import load_road_graph

    sq, _ = open_sequence(base, profile=prof)
    graph = load_road_graph(sq)
    return [(r.model_dump(mode="json"), xy) for r, xy in town_routes(base, graph, seed=route_seed, counts=town_counts)]


def episode_job(job) -> dict:
    world, variant, model, route_json, xy = job
    from kitti_lang.errors import KittiLangError
    from kitti_lang.replay.annotations import Route
    from kitti_lang.replay.loop import RouteTask, run_episode

    settings, snap = variant_settings(variant)
    route = Route.model_validate(route_json)
    sq, _, db = _world(world)
    try:
        tokens = list(_encoder().encode(route.instruction))
    except KittiLangError as e:
        return {"world": world, "variant": variant, "route": route.id, "success": False, "failure": f"NLE: {e}",
                "steps": 0}
    if xy is None:  # a KITTI twin: the annotated route, seeded as `kitti-lang replay` seeds it
        from kitti_lang.replay.run import task_from_route

        t = task_from_route(route, sq.velo2world("gt"))
        task = RouteTask(t.route_id, t.instruction, tokens, t.start, t.gt_route_xy, t.gt_waypoints_xy, t.gt_tokens)
    else:  # a town: as the route benchmark drives it
        from kitti_lang.eval.benchmark import route_task

        task = route_task(route, np.asarray(xy), tokens)
        settings = settings.model_copy(update={"seed": zlib.crc32(route.id.encode()) % 100_000 + settings.seed})
    t0 = time.time()
    res = run_episode(db, _predictor(model, snap), task, settings)
    return {"world": world, "variant": variant, "route": route.id, "turns": route.turns, "success": bool(res.success),
            "failure": res.failure, "steps": res.steps, "seconds": round(time.time() - t0, 1)}


def run_selection(worlds: list[str], variants: list[str], model: str = "cnn-d", town_counts: dict[int, int] | None = None,
                  jobs: int = 1, progress=None) -> dict:
    """Drive every route of ``worlds`` with every variant; the table and the choice (JSON-ready)."""
    from kitti_lang.eval.parallel import run_jobs

    check_worlds(worlds)
    for v in variants:
        variant_settings(v)
    town_counts = town_counts or {1: 8, 2: 4, 3: 2}
    prebuild(worlds, progress)
    work = []
    for w in worlds:
        for route_json, xy in world_tasks(w, town_counts):
            for v in variants:
                work.append((w, v, model, route_json, None if xy is None else np.asarray(xy).tolist()))
    t0 = time.time()
    rows = run_jobs(episode_job, work, n_jobs=jobs, progress=progress, what="episodes")
    table = {v: {w: [0, 0] for w in worlds} for v in variants}
    for r in rows:
        c = table[r["variant"]][r["world"]]
        c[0] += int(r["success"])
        c[1] += 1
    totals = {v: sum(c[0] for c in table[v].values()) for v in variants}
    order = {v: (0 if v == "current" else 1, list(VARIANTS).index(v)) for v in variants}
    chosen = sorted(variants, key=lambda v: (-totals[v], order[v]))[0]
    return {"worlds": worlds, "variants": {v: VARIANTS[v][0] for v in variants}, "model": model,
            "town_counts": {str(k): n for k, n in town_counts.items()}, "criterion": SELECT_CRITERION,
            "table": table, "totals": totals, "episodes_per_variant": math.floor(len(rows) / max(1, len(variants))),
            "chosen": chosen, "rows": rows, "seconds": round(time.time() - t0, 1)}
