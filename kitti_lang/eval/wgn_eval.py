"""``kitti-lang wgn eval --jobs N``: the worlds of a waypoint-network evaluation as parallel jobs
(:func:`kitti_lang.eval.parallel.run_jobs`: processes or Ray tasks), merged into the results of one pass.

Each job is one world (:func:`kitti_lang.waypoint.pipeline.evaluate_world`), computed from its arguments
alone: the worlds are built in the calling process first (a worker may not start processes of its own), the
worker loads the same checkpoints (torch with 1 thread, as the command does) and reads the same
cached evaluation set, and :func:`kitti_lang.waypoint.pipeline.assemble_results` puts the parts in the order
of ``--worlds``. So the results are those of ``--jobs 1`` for any number of jobs and executor, except the
wall-time fields (``seconds``, ``load_s``, ``build_s``); the report pages print none of them.
"""

from __future__ import annotations

from functools import lru_cache


def predictor_spec(models=(), checkpoints=(), no_snap: bool = False) -> tuple:
    """What a worker needs to load the same predictors: (models, checkpoint folders as strings, no_snap)."""
    from pathlib import Path

    return tuple(models), tuple(str(Path(c)) for c in checkpoints or ()), bool(no_snap)


@lru_cache(maxsize=2)
def _predictors(spec: tuple) -> dict:
    from kitti_lang.waypoint.pipeline import load_predictors

    models, checkpoints, no_snap = spec
    return load_predictors(models, checkpoints, no_snap)


def world_job(job: tuple) -> dict:
    """(predictor spec, world, base poses, yaws) -> the world's part, with its log lines."""
    from kitti_lang.waypoint.pipeline import evaluate_world

    spec, world, n, yaws = job
    lines: list[str] = []
    part = evaluate_world(_predictors(spec), world, n, tuple(yaws), log=lines.append)
    part["log"] = lines
    return part


def evaluate_worlds(spec: tuple, worlds: list[str], n: int, yaws, jobs: int = 1, executor: str = "local",
                    address: str | None = None, progress=None, log=None, predictors: dict | None = None) -> dict:
    """The results of :func:`kitti_lang.waypoint.pipeline.evaluate` for the predictors of ``spec`` (loaded here
    unless given as ``predictors``), the worlds as ``jobs`` parallel jobs; ``jobs`` 1 on the local executor:
    world by world in this process, logging as it goes."""
    from kitti_lang.errors import ConfigError
    from kitti_lang.eval.parallel import run_jobs
    from kitti_lang.waypoint.pipeline import assemble_results, evaluate

    dup = sorted({w for w in worlds if worlds.count(w) > 1})
    if dup:
        raise ConfigError(f"--worlds: {', '.join(dup)} given more than once")
    preds = predictors if predictors is not None else _predictors(spec)
    yaws = tuple(yaws)
    if jobs <= 1 and executor == "local":
        return evaluate(preds, worlds, n, yaws, progress, log)
    from kitti_lang.waypoint.dataset import open_world

    # worlds (twin or town, map database) are built here first, once each: a job runs in a daemon worker process,
    # which may not start the build's own worker processes ("daemonic processes are not allowed to have children")
    for w in worlds:
        open_world(w, progress=progress)
    parts = run_jobs(world_job, [(spec, w, n, yaws) for w in worlds], n_jobs=jobs, progress=progress,
                     what="worlds", executor=executor, address=address)
    for p in parts:
        for line in p.pop("log"):
            if log:
                log(line)
    return assemble_results(preds, worlds, n, yaws, parts)
