"""Tables IV/V: the route benchmark in procedural towns (the paper's LCSD: 70 routes a town, 40 with one
turn, 20 with two, 10 with three).

For each town the routes are generated on its road graph (:mod:`kitti_lang.eval.routes`), each with an
instruction in natural language. Every episode runs the full loop: the NLE encodes the instruction, then
the waypoint network and the planner drive it closed-loop on the town's map database (built from the
town's simulated drive). An episode succeeds when the car passes all ground-truth waypoints and reaches
the destination. Episodes are independent jobs (seeded from the route id), so ``--jobs`` does not change
the numbers.
"""

from __future__ import annotations

import math
import zlib
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

if TYPE_CHECKING:
    import pandas as pd

from kitti_lang.replay.loop import ReplaySettings, RouteTask



class BenchmarkSettings(BaseModel):
    model_config = ConfigDict(extra="forbid")

    towns: list[str] = ["town1", "town2"]
    models: list[str] = ["cnn-d", "ed", "ed-nosem"]
    town_seed: int | None = Field(None, description="generate towns from this seed instead of the named ones")
    route_seed: int = 0
    counts: dict[int, int] = {1: 40, 2: 20, 3: 10}
    replay: ReplaySettings = Field(default_factory=ReplaySettings)


def _world(town: str):
    """(MapDB, RoadGraph, data root) of a town under the active realism profile, cached per worker process."""
    from kitti_lang.synth.profiles import resolve_profile_name

    return _world_under(town, resolve_profile_name())


@lru_cache(maxsize=4)
def _world_under(town: str, profile: str):
    from kitti_lang.mapdb import MapDB
    from kitti_lang.sources import open_sequence
    from kitti_lang.truth import load_road_graph

    sq, info = open_sequence(town, profile=profile)
    graph = load_road_graph(sq)
    return MapDB.for_sequence(sq, info, poses="gt"), graph, info


@lru_cache(maxsize=4)
def _predictor(model: str):
    from kitti_lang.waypoint import WaypointPredictor

    return WaypointPredictor.load(model)


@lru_cache(maxsize=1)
def _encoder():
    from kitti_lang.language import NaturalLanguageEncoder

    return NaturalLanguageEncoder.load()


def town_name(settings: BenchmarkSettings, town: str) -> str:
    return town if settings.town_seed is None else f"{town}-seed{settings.town_seed}"


def make_routes(town: str, settings: BenchmarkSettings):
    from kitti_lang.eval.routes import town_routes

    _, graph, _ = _world(town)
    return town_routes(town, graph, seed=settings.route_seed, counts=settings.counts)


def route_task(route, xy: np.ndarray, tokens: list[str]) -> RouteTask:
    f0 = route.start_frame
    d = xy[min(f0 + 2, len(xy) - 1)] - xy[f0]
    start = (float(xy[f0, 0]), float(xy[f0, 1]), math.atan2(d[1], d[0]))
    wps = np.array([xy[w.frame] for w in route.waypoints])
    return RouteTask(route.id, route.instruction, tokens, start, xy[route.start_frame:route.end_frame + 1], wps,
                     [w.token for w in route.waypoints])


def episode_job(job) -> dict:
    town, model, route_json, xy, settings_json = job
    from kitti_lang.errors import KittiLangError
    from kitti_lang.replay.annotations import Route
    from kitti_lang.replay.loop import run_episode

    route = Route.model_validate(route_json)
    settings = ReplaySettings.model_validate(settings_json)
    settings = settings.model_copy(update={"seed": zlib.crc32(route.id.encode()) % 100_000 + settings.seed})
    db, _, _ = _world(town)
    try:
        tokens = list(_encoder().encode(route.instruction))
        nle_error = ""
    except KittiLangError as e:
        tokens, nle_error = [], str(e)
    row = {"town": town, "model": model, "route": route.id, "turns": route.turns, "instruction": route.instruction,
           "gt_tokens": " ".join(route.encoding), "nle_tokens": " ".join(tokens), "nle_exact": tokens == route.encoding}
    if not tokens:
        return {**row, "success": False, "failure": f"NLE: {nle_error}", "steps": 0, "distance_m": 0.0}
    res = run_episode(db, _predictor(model), route_task(route, np.asarray(xy), tokens), settings)
    return {**row, "success": res.success, "failure": res.failure, "steps": res.steps,
            "distance_m": round(res.distance_m, 1), "waypoints": f"{res.waypoints_passed}/{res.waypoints_total}"}


# what an episode job imports (torch through the predictor and the encoder): a Ray worker imports them while
# the driver opens the towns and makes the routes
EPISODE_MODULES = ("kitti_lang.eval.benchmark", "kitti_lang.replay.loop", "kitti_lang.replay.annotations",
                   "kitti_lang.language", "kitti_lang.sources", "kitti_lang.mapdb", "kitti_lang.truth",
                   "kitti_lang.waypoint.nets", "kitti_lang.waypoint.predictor")


def run_benchmark(settings: BenchmarkSettings, jobs: int = 1, progress=None, executor: str = "local",
                  address: str | None = None):
    """Every episode of ``settings``: (DataFrame of rows, sources by town name)."""
    return run_benchmarks([settings], jobs=jobs, progress=progress, executor=executor, address=address)[0]


def run_benchmarks(settings_list: list[BenchmarkSettings], jobs: int = 1, progress=None, executor: str = "local",
                   address: str | None = None) -> list[tuple["pd.DataFrame", dict]]:
    """:func:`run_benchmark` of each settings (for example one per unseen town seed), all episodes in one pool of
    workers: the workers start once, and none waits at the end of one settings' episodes for the next.

    Within each town the episodes are handed out longest route first (so the last jobs of the run are short ones
    and no worker idles long at its end); the rows come back in the canonical order (route, then model), so the
    tables do not depend on it."""
    import pandas as pd

    from kitti_lang.eval.parallel import run_jobs, session

    work, owner, sources = [], [], [{} for _ in settings_list]
    with session(executor, jobs, address, warm=EPISODE_MODULES):  # Ray starts while the towns are opened
        for k, settings in enumerate(settings_list):
            for town in settings.towns:
                name = town_name(settings, town)
                _, _, info = _world(name)
                sources[k][town] = info.as_dict()
                for route, xy in make_routes(name, settings):
                    for model in settings.models:
                        work.append((name, model, route.model_dump(mode="json"), xy,
                                     settings.replay.model_dump(mode="json")))
                        owner.append(k)
        order = longest_first(work)
        done = run_jobs(episode_job, [work[i] for i in order], n_jobs=jobs, progress=progress, what="episodes",
                        executor=executor, address=address)
    rows = [None] * len(work)
    for i, row in zip(order, done):
        rows[i] = row
    return [(pd.DataFrame([r for r, o in zip(rows, owner) if o == k]), sources[k]) for k in range(len(settings_list))]


def longest_first(work: list) -> list[int]:
    """Indices of ``work`` (episode jobs) in hand-out order: towns in their order, within a town the longest
    routes (start to end frame, 1 m apart) first, ties in job order."""
    first_seen: dict[str, int] = {}
    for i, (town, *_rest) in enumerate(work):
        first_seen.setdefault(town, i)

    def length(i: int) -> int:
        route = work[i][2]
        return route["end_frame"] - route["start_frame"]
    return sorted(range(len(work)), key=lambda i: (first_seen[work[i][0]], -length(i), i))


def table(df) -> "pd.DataFrame":
    """Successes per town, model and number of turns, in the paper's form."""
    import pandas as pd

    out = []
    for (town, model), g in df.groupby(["town", "model"]):
        rec = {"town": town, "model": model}
        for t in sorted(g["turns"].unique()):
            gt = g[g["turns"] == t]
            rec[f"{t} turn{'s' if t > 1 else ''}"] = f"{int(gt['success'].sum())}/{len(gt)}"
        out.append(rec)
    return pd.DataFrame(out)
