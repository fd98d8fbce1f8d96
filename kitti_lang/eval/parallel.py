"""Run independent jobs in worker processes with results identical for any ``--jobs``.

Every job carries its own seed and is computed from its inputs alone, so the order and the process it
runs in do not matter; results are returned in job order. ``jobs=1`` runs in this process."""

from __future__ import annotations

import multiprocessing as mp
from collections.abc import Callable, Sequence


def run_jobs(fn: Callable, jobs: Sequence, n_jobs: int = 1, initializer: Callable | None = None,
             initargs: tuple = (), progress: Callable[[int, int, str], None] | None = None, what: str = "jobs") -> list:
    jobs = list(jobs)
    out = [None] * len(jobs)
    if n_jobs <= 1 or len(jobs) <= 1:
        if initializer:
            initializer(*initargs)
        for i, j in enumerate(jobs):
            out[i] = fn(j)
            if progress:
                progress(i + 1, len(jobs), what)
        return out
    ctx = mp.get_context("spawn")  # no inherited OMPL/torch state: each worker starts clean
    with ctx.Pool(n_jobs, initializer=initializer, initargs=initargs) as pool:
        for k, (i, res) in enumerate(pool.imap_unordered(_indexed, [(fn, i, j) for i, j in enumerate(jobs)])):
            out[i] = res
            if progress:
                progress(k + 1, len(jobs), what)
    return out


def _indexed(arg):
    fn, i, job = arg
    return i, fn(job)

