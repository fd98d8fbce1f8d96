"""Run independent jobs in worker processes with results identical for any ``--jobs`` and executor.

Every job carries its own seed and is computed from its inputs alone, so the order and the process (or
machine) it runs in do not matter; results are returned in job order. ``jobs=1`` runs in this process.

Executors: ``local`` (``n_jobs`` spawned worker processes on this machine) and ``ray`` (Ray tasks on a
private local Ray instance or a cluster at ``address``; see :mod:`kitti_lang.eval.ray_backend`, the only
module that imports ray)."""

from __future__ import annotations

import multiprocessing as mp
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager

from kitti_lang.errors import ConfigError

EXECUTORS = ("local", "ray")


def run_jobs(fn: Callable, jobs: Sequence, n_jobs: int = 1, initializer: Callable | None = None,
             initargs: tuple = (), progress: Callable[[int, int, str], None] | None = None, what: str = "jobs",
             executor: str = "local", address: str | None = None) -> list:
    jobs = list(jobs)
    check_executor(executor, address)
    if executor == "ray":
        from kitti_lang.eval.ray_backend import run_jobs_ray

        return run_jobs_ray(fn, jobs, n_jobs, initializer, initargs, progress, what, address)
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


@contextmanager
def session(executor: str = "local", n_jobs: int = 1, address: str | None = None,
            warm: Sequence[str] = ()) -> Iterator[None]:
    """Around a command's preparation and its :func:`run_jobs` calls: with ``executor="ray"`` Ray starts (or is
    joined) now, in the background, its workers import ``warm`` (the jobs' modules) meanwhile, and every
    run_jobs inside uses that one instance (see :func:`kitti_lang.eval.ray_backend.session`). Local: nothing."""
    check_executor(executor, address)
    if executor != "ray":
        yield
        return
    from kitti_lang.eval.ray_backend import session as ray_session

    with ray_session(address, n_jobs, warm):
        yield


def check_executor(executor: str, address: str | None) -> None:
    """One-line error for an unknown ``--executor``, an ``--address`` without ``--executor ray``, or an address
    where nothing listens (checked in a few seconds, before the command does any work)."""
    if executor not in EXECUTORS:
        raise ConfigError(f"--executor {executor!r}: expected one of {', '.join(EXECUTORS)}")
    if address is not None and executor != "ray":
        raise ConfigError(f"--address {address}: only used with --executor ray")
    if address is not None and address != "auto":  # fail before any work when the cluster cannot be reached
        from kitti_lang.eval.ray_backend import check_reachable

        check_reachable(address)


def _indexed(arg):
    fn, i, job = arg
    return i, fn(job)
