"""The Ray executor of :func:`kitti_lang.eval.parallel.run_jobs` (the only module that imports ray).

The jobs are the same jobs as with local worker processes: every job carries its own seed and is computed
from its inputs alone, so the results (returned in job order) are byte-identical to ``--jobs 1``.

- ``address=None``: start a private Ray instance on this machine (loopback only, no dashboard, ``n_jobs``
  CPUs) and stop it when the jobs are done (inside a :func:`session`: at its end), also on an error or Ctrl-C:
  no process outlives the command.
- ``address="auto"`` (a cluster started with ``ray start`` on this machine), ``"HOST:PORT"`` (the head's GCS
  port, default 6379) or ``"ray://HOST:PORT"`` (Ray Client, default port 10001): join that cluster; on leaving
  only this driver disconnects, the cluster keeps running. An address that cannot be reached within
  ``CONNECT_TIMEOUT_S`` is a one-line :class:`ClusterError`.
- If Ray is already initialised in this process (a test fixture, a notebook), that instance is used and left
  running.

Large read-only inputs travel once: the initializer's arguments are put in Ray's object store and each
worker process runs the initializer once; map databases, worlds and checkpoints are read by the workers from
the cache folder and the package (``KITTI_LANG_CACHE``, ``KITTI_ROOT``, ``KITTI_LANG_SEQUENCES``,
``KITTI_LANG_WGN_DIR`` and ``KITTI_LANG_PROFILE`` travel with every task and are set in the worker while it
runs), so on a cluster that folder should be on shared storage; a worker that finds no cache entry builds it
(cache entries are deterministic and written atomically). Every task asks for one CPU; ``n_jobs`` caps the
tasks in flight (``<= 0``: all CPUs of the cluster).

What makes Ray cheap here (issue 16: a sweep ran +250 % slower than ``--jobs 2``):

- no ``runtime_env``: a job with one makes Ray discard its prestarted workers and start new ones for the
  first task (a Python start and ``import ray`` each, seconds under load); the environment travels with the
  tasks instead (above), which also keeps it right when one instance serves several realism profiles;
- the private instance runs its workers at the driver's niceness (``worker_niceness`` 0): Ray's default adds
  15, and on a loaded machine those workers then got a small share of the CPU (their imports took 25 s of
  wall for 3 s of CPU, against 9 s in a local worker process);
- :func:`session` starts (or joins) Ray in a background thread and has every worker import the jobs'
  modules (``warm``) while the caller prepares the inputs, and keeps the instance for every
  :func:`run_jobs_ray` inside it (a sweep of two realism profiles starts Ray once).
"""

from __future__ import annotations

import os
import socket
import threading
import uuid
import warnings
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager

from kitti_lang.errors import KittiLangError

CONNECT_TIMEOUT_S = 5.0
CANCEL_WAIT_S = 10.0  # after an error: how long to wait for the cancelled tasks to end
LOCAL_OBJECT_STORE_BYTES = 200 * 1024 * 1024  # the private instance: our objects are small (job arguments)
CLIENT_TIMEOUTS = {"RAY_CLIENT_INITIAL_CONNECTION_TIMEOUT_S": "4", "RAY_CLIENT_MAX_CONNECTION_TIMEOUT_S": "4"}  # 3 tries
FORWARDED_ENV = ("KITTI_LANG_CACHE", "KITTI_ROOT", "KITTI_LANG_SEQUENCES", "KITTI_LANG_WGN_DIR", "KITTI_LANG_PROFILE",
                 "XDG_CACHE_HOME")


class ClusterError(KittiLangError):
    """The Ray cluster cannot be reached or Ray cannot start."""


LOCAL_SYSTEM_CONFIG = {"worker_niceness": 0}  # the private instance: workers as nice as the command (Ray: +15)

_INITIALISED: set[str] = set()  # per worker process: the run ids whose initializer ran here


def _call(fn: Callable, index: int, job, run_id: str, initializer: Callable | None, initargs, env: dict):
    """One job in a worker: the driver's environment (``env``: name -> value, None to unset) while it runs."""
    old = {k: os.environ.get(k) for k in env}
    _set_env(env)
    try:
        if initializer is not None and run_id not in _INITIALISED:
            initializer(*initargs)
            _INITIALISED.add(run_id)
        return index, fn(job)
    finally:
        _set_env(old)


def _set_env(env: dict) -> None:
    for k, v in env.items():
        if v is None:
            os.environ.pop(k, None)
        else:
            os.environ[k] = v


def _warm(modules: tuple[str, ...]) -> int:
    """Import the jobs' modules in a worker before its first job (while the driver prepares the inputs)."""
    import importlib

    for m in modules:
        importlib.import_module(m)
    return os.getpid()


def task_env(owned: bool) -> dict:
    """The environment every task carries: the forwarded variables set here; on the private instance also those
    unset here (its workers are this process's children and must see what a local worker process would)."""
    return {k: os.environ.get(k) for k in FORWARDED_ENV if owned or os.environ.get(k)}


def _host_port(address: str, default_port: int) -> tuple[str, int]:
    rest = address.split("://", 1)[-1]
    host, _, port = rest.rpartition(":")
    if not host:
        host, port = rest, str(default_port)
    try:
        return host.strip("[]"), int(port)
    except ValueError:
        raise ClusterError(f"--address {address!r}: expected auto, HOST:PORT or ray://HOST:PORT") from None


def check_reachable(address: str) -> None:
    """Fail fast with one line when nothing listens at the address (Ray itself would retry for a minute)."""
    host, port = _host_port(address, 10001 if address.startswith("ray://") else 6379)
    try:
        with socket.create_connection((host, port), timeout=CONNECT_TIMEOUT_S):
            pass
    except OSError as e:
        why = "timed out" if isinstance(e, socket.timeout) else (e.strerror or str(e))
        raise ClusterError(f"--address {address}: cannot reach a Ray cluster at {host}:{port} ({why} within "
                           f"{CONNECT_TIMEOUT_S:.0f} s); start one with `ray start --head` or check the address") from None


def connect(address: str | None, n_jobs: int):
    """Initialise Ray for ``address``; returns ``(ray module, whether this call started/joined it)``."""
    if address is not None and address != "auto":
        check_reachable(address)
    for k, v in CLIENT_TIMEOUTS.items():  # read by Ray Client at import; a user's own setting wins
        os.environ.setdefault(k, v)
    import ray

    if ray.is_initialized():
        return ray, False
    kw = dict(include_dashboard=False, log_to_driver=True, logging_level="ERROR")
    if address is None:
        kw.update(address="local", num_cpus=max(1, n_jobs if n_jobs > 0 else (os.cpu_count() or 1)),
                  _node_ip_address="127.0.0.1", object_store_memory=LOCAL_OBJECT_STORE_BYTES,
                  _system_config=dict(LOCAL_SYSTEM_CONFIG))
    else:
        kw["address"] = address
        if address.startswith("ray://"):
            kw.pop("include_dashboard")
            kw.pop("logging_level")
    try:
        with warnings.catch_warnings():  # Ray Client warns before it raises; the error below says it in one line
            warnings.simplefilter("ignore")
            ray.init(**kw)
    except ConnectionError as e:
        hint = ("" if os.environ.get("RAY_AUTH_MODE") else "; a cluster started with `ray start` uses token "
                "authentication by default: set RAY_AUTH_MODE=token (and its token) in this shell")
        raise ClusterError(f"--address {address}: cannot connect to the Ray cluster ({str(e).splitlines()[0]}); "
                           f"start one with `ray start --head` or check the address{hint}") from None
    except (RuntimeError, ValueError) as e:
        if ray.is_initialized():
            ray.shutdown()
        raise ClusterError(f"Ray could not start{' at --address ' + address if address else ''}: "
                           f"{str(e).splitlines()[0]}") from None
    return ray, True


def run_jobs_ray(fn: Callable, jobs: Sequence, n_jobs: int = 1, initializer: Callable | None = None,
                 initargs: tuple = (), progress: Callable[[int, int, str], None] | None = None, what: str = "jobs",
                 address: str | None = None) -> list:
    """``fn(job)`` for every job as Ray tasks; results in job order (see the module docstring)."""
    jobs = list(jobs)
    out = [None] * len(jobs)
    if not jobs:
        return out
    held = _SESSION if _SESSION is not None and _SESSION.address == address else None
    if held is not None:
        ray, owned, close = held.get(), held.owned, False
    else:
        (ray, owned), close = connect(address, n_jobs), True
    pending: list = []
    try:
        limit = n_jobs if n_jobs > 0 else max(1, int(ray.cluster_resources().get("CPU", 1)))
        task = ray.remote(num_cpus=1, max_retries=0)(_call)
        fn_ref = ray.put(fn)
        init_ref = ray.put(tuple(initargs)) if initializer is not None else None
        env_ref = ray.put(task_env(owned))
        run_id = uuid.uuid4().hex
        todo = list(enumerate(jobs))[::-1]
        done = 0
        while todo or pending:
            while todo and len(pending) < limit:
                i, job = todo.pop()
                pending.append(task.remote(fn_ref, i, job, run_id, initializer, init_ref, env_ref))
            # a short timeout: the wait returns to Python now and then, so that Ctrl-C gets through
            ready, pending = ray.wait(pending, num_returns=1, timeout=0.5)
            for ref in ready:
                try:
                    i, res = ray.get(ref)
                except ray.exceptions.RayTaskError as e:
                    cause = getattr(e, "cause", None)
                    if isinstance(cause, Exception):
                        raise cause from None
                    raise ClusterError(f"a Ray task of {what} failed: {str(e).splitlines()[0]}") from None
                except ray.exceptions.RayError as e:  # a worker or node died
                    raise ClusterError(f"a Ray task of {what} was lost: {str(e).splitlines()[0]}") from None
                out[i] = res
                done += 1
                if progress:
                    progress(done, len(jobs), what)
        return out
    finally:
        _cancel(ray, pending)
        if owned and close:
            ray.shutdown()


def _cancel(ray, pending: list) -> None:
    """An error or Ctrl-C: stop the tasks still in flight and wait (a few seconds at most) until Ray has seen
    them end. A force-cancel kills the worker process; returning before Ray has noticed would let the next
    call's first task be leased to that dying worker ("the worker died unexpectedly")."""
    for ref in pending:
        try:
            ray.cancel(ref, force=True)
        except Exception:
            pass
    if pending:
        try:
            ray.wait(pending, num_returns=len(pending), timeout=CANCEL_WAIT_S)
        except Exception:
            pass


class _Session:
    """Ray started (or joined) in a background thread, its workers warmed; :meth:`get` waits for it.

    The thread lives until :meth:`close`: Ray's processes are started with a parent-death signal, which Linux
    sends when the *thread* that started them ends, so a thread that returned after ``ray.init`` would take the
    private instance down with it."""

    def __init__(self, address: str | None, n_jobs: int, warm: tuple[str, ...]):
        self.address, self.n_jobs, self.warm = address, n_jobs, warm
        self.ray, self.owned, self.error = None, False, None
        self.warm_refs: list = []
        self._ready, self._done = threading.Event(), threading.Event()
        self._thread = threading.Thread(target=self._start, name="kitti-lang-ray", daemon=True)
        self._thread.start()

    def _start(self) -> None:
        try:
            self.ray, self.owned = connect(self.address, self.n_jobs)
            if self.warm:
                n = self.n_jobs if self.n_jobs > 0 else max(1, int(self.ray.cluster_resources().get("CPU", 1)))
                task = self.ray.remote(num_cpus=1, max_retries=0)(_warm)
                self.warm_refs = [task.remote(self.warm) for _ in range(n)]
        except BaseException as e:  # raised in the caller's thread by get()
            self.error = e
        finally:
            self._ready.set()
        self._done.wait()

    def _wait_ready(self) -> None:
        while not self._ready.wait(0.2):  # short waits: Ctrl-C gets through
            pass

    def get(self):
        self._wait_ready()
        if self.error is not None:
            raise self.error
        return self.ray

    def close(self) -> None:
        self._wait_ready()
        try:
            if self.owned and self.ray is not None and self.ray.is_initialized():
                self.ray.shutdown()  # warm-up tasks still running end with the instance
        finally:
            self._done.set()
            self._thread.join(5.0)


_SESSION: _Session | None = None


@contextmanager
def session(address: str | None = None, n_jobs: int = 1, warm: Sequence[str] = ()) -> Iterator[_Session]:
    """Start (or join) Ray now, in the background, and use that instance for every :func:`run_jobs_ray` inside;
    ``warm``: modules every worker imports before its first job. A private instance stops at the end (also on
    an error or Ctrl-C). Nested sessions use the outer one. Yields the session (``.get()`` waits for Ray)."""
    global _SESSION
    if _SESSION is not None:
        yield _SESSION
        return
    if address is not None and address != "auto":
        check_reachable(address)  # one line now, not after the caller's preparation
    _SESSION = _Session(address, n_jobs, tuple(warm))
    try:
        yield _SESSION
    finally:
        held, _SESSION = _SESSION, None
        held.close()


def start_local(n_cpus: int = 2) -> str:
    """Start a private local Ray instance in this process (loopback, no dashboard) and return its session
    folder; for tests and notebooks, which then call :func:`shutdown`."""
    ray, _ = connect(None, n_cpus)
    return session_dir()


def session_dir() -> str:
    """The session folder of the Ray instance this process is connected to ('' when none); every process of
    a local instance has it on its command line."""
    import ray

    if not ray.is_initialized():
        return ""
    node = getattr(ray._private.worker, "_global_node", None)
    return str(node.get_session_dir_path()) if node is not None else ""


def shutdown() -> None:
    """Disconnect from Ray; a local instance started by this process stops with all its processes."""
    import ray

    if ray.is_initialized():
        ray.shutdown()
