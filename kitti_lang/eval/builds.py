"""Build jobs for :func:`kitti_lang.eval.parallel.run_jobs`: twins and towns of several sequences, and waypoint
datasets of several worlds (``kitti-lang twin --seq 11,12``, ``town --name``, ``wgn dataset``, ``train wgn``).

Every job is computed from its arguments alone (each twin, town and dataset is seeded by its settings), so
the files and the cache entries are byte-identical for any ``--jobs`` and executor. A job that runs beside
others casts its scans in one process (``workers=1``): the executor already uses the cores.
"""

from __future__ import annotations

from pathlib import Path


def twin_job(job: tuple) -> object:
    """(seq, out_root, frames slice as (start, stop, step), seed, workers[, profile]) -> BuildReport."""
    from kitti_lang.synth.build import build_twin

    seq, out, sl, seed, workers, *rest = job
    return build_twin(seq, out, slice(*sl) if sl else None, seed, None, workers=workers, profile=rest[0] if rest else None)


def town_job(job: tuple) -> object:
    """(name, out_root, TownSettings, frames slice as (start, stop, step), workers[, profile]) -> BuildReport."""
    from kitti_lang.synth.build import build_town

    name, out, town, sl, workers, *rest = job
    return build_town(name, out, town, slice(*sl) if sl else None, None, workers=workers, profile=rest[0] if rest else None)


def build_sequences(fn, jobs: list, n_jobs: int, executor: str, address: str | None, progress=None, what: str = "builds"):
    """Run twin or town jobs; returns their BuildReports in job order."""
    from kitti_lang.eval.parallel import run_jobs

    for j in jobs:
        Path(j[1]).mkdir(parents=True, exist_ok=True)
    return run_jobs(fn, jobs, n_jobs=n_jobs, progress=progress, what=what, executor=executor, address=address)


def dataset_job(job: tuple) -> dict:
    """(world, n, SamplingSettings, LabelSettings, BevSpec, seed, yaws, lateral) -> summary of the cached dataset."""
    import time

    from kitti_lang.waypoint.dataset import cached_world_data, open_world

    name, n, sampling, labels, spec, seed, yaws, lateral = job
    t0 = time.time()
    w = open_world(name)
    d, key = cached_world_data(w, n, sampling, labels, spec, seed, yaws, lateral)
    return {"world": w.name, "describe": w.describe(), "key": key, "samples": len(d), "summary": d.summary(),
            "seconds": d.meta.get("seconds"), "cache": d.meta.get("cache"), "job_s": round(time.time() - t0, 1)}


def build_datasets(requests: list[tuple], n_jobs: int = 1, executor: str = "local", address: str | None = None,
                   progress=None) -> list[dict]:
    """Waypoint datasets for ``requests`` (the arguments of :func:`dataset_job`), built into the cache.

    The worlds (twin or town, map database) are built here first, once each, before the jobs start (workers
    would race on the same cache entries); the jobs then sample the BEVs, the costly part."""
    from kitti_lang.eval.parallel import run_jobs
    from kitti_lang.waypoint.dataset import open_world

    for name in dict.fromkeys(r[0] for r in requests):
        open_world(name, progress=progress)
    return run_jobs(dataset_job, requests, n_jobs=n_jobs, progress=progress, what="waypoint datasets",
                    executor=executor, address=address)


def train_data_requests(settings, spec) -> list[tuple]:
    """The datasets that :func:`kitti_lang.waypoint.pipeline.train` reads for ``settings`` (base worlds with seeds
    seed, seed+1, ...; fine-tuning worlds from FINETUNE_SEED with plain sampling), as :func:`dataset_job` requests:
    built ahead on an executor, training then finds them in the cache."""
    from kitti_lang.waypoint.pipeline import FINETUNE_SEED

    d = settings.data
    out = [(w, d.sampling.poses, d.sampling, d.labels, spec, d.seed + k, None, True) for k, w in enumerate(d.worlds)]
    if settings.finetune is not None and settings.finetune.worlds:
        ft = settings.finetune
        fs = d.sampling.model_copy(update={"skew_share": 0.0})
        out += [(w, ft.poses, fs, d.labels, spec, FINETUNE_SEED + k, None, True) for k, w in enumerate(ft.worlds)]
    return out
