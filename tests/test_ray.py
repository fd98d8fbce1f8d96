"""The Ray executor of run_jobs: the same results as --jobs 1 (a tiny Table VI sweep, byte for byte), job errors,
progress, one-line errors for a cluster that cannot be reached, and no Ray process left after shutdown.

Ray takes 15-30 s to start, so the tests share one local instance (loopback, 2 CPUs, no dashboard)."""

from __future__ import annotations

import os
import time
from contextlib import ExitStack
from pathlib import Path

import pytest

from kitti_lang.errors import ConfigError, DataError
from kitti_lang.eval import ray_backend as rb
from kitti_lang.eval.parallel import run_jobs


def run_cli(capsys, *args) -> tuple[int, str, str]:
    from kitti_lang.cli import main

    with pytest.raises(SystemExit) as exc:
        main(list(args))
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


# ---- no Ray instance needed ----------------------------------------------------------------------------------

def test_unreachable_cluster_is_a_quick_one_line_error(capsys):
    t0 = time.perf_counter()
    with pytest.raises(rb.ClusterError, match=r"--address 127\.0\.0\.1:1: cannot reach a Ray cluster at 127\.0\.0\.1:1"):
        run_jobs(abs, [1, 2], 2, executor="ray", address="127.0.0.1:1")
    with pytest.raises(rb.ClusterError, match=r"cannot reach a Ray cluster at 127\.0\.0\.1:1 "):
        run_jobs(abs, [1, 2], 2, executor="ray", address="ray://127.0.0.1:1")
    assert time.perf_counter() - t0 < 2 * rb.CONNECT_TIMEOUT_S
    code, _, err = run_cli(capsys, "sweep", "--seqs", "04", "--executor", "ray", "--address", "127.0.0.1:1")
    assert code == 1 and err.strip().count("\n") == 0 and err.startswith("error: --address 127.0.0.1:1: cannot reach")


def test_a_refused_connection_names_token_authentication(monkeypatch):
    """Ray 2.60's `ray start` turns token authentication on: a driver without RAY_AUTH_MODE=token is refused
    ('Failed to connect to Ray cluster'), and the one-line error says what to set."""
    import ray

    def refused(**kw):
        raise ConnectionError("Failed to connect to Ray cluster at 127.0.0.1:6379\nmore lines")

    monkeypatch.setattr(ray, "is_initialized", lambda: False)
    monkeypatch.setattr(ray, "init", refused)
    monkeypatch.delenv("RAY_AUTH_MODE", raising=False)
    with pytest.raises(rb.ClusterError) as e:
        rb.connect("auto", 1)
    msg = str(e.value)
    assert "--address auto: cannot connect" in msg and "RAY_AUTH_MODE=token" in msg and "\n" not in msg
    monkeypatch.setenv("RAY_AUTH_MODE", "token")  # set already: no hint
    with pytest.raises(rb.ClusterError) as e:
        rb.connect("auto", 1)
    assert "RAY_AUTH_MODE" not in str(e.value)


def test_executor_options_are_checked(capsys):
    code, _, err = run_cli(capsys, "sweep", "--seqs", "04", "--executor", "dask")
    assert code == 1 and "--executor 'dask': expected one of local, ray" in err
    code, _, err = run_cli(capsys, "benchmark", "--address", "auto")
    assert code == 1 and "--address auto: only used with --executor ray" in err
    with pytest.raises(rb.ClusterError, match="expected auto, HOST:PORT or ray://HOST:PORT"):
        rb.connect("ray://head:port", 1)


# ---- one local Ray instance for the rest ---------------------------------------------------------------------

@pytest.fixture(scope="module")
def ray_session():
    """The session folder of one private instance, started as a command starts it: by a session, in a
    background thread (the instance must outlive that thread's start), with warmed workers."""
    with ExitStack() as stack:
        held = stack.enter_context(rb.session(None, 2, warm=("kitti_lang.eval.sweep",)))
        held.get()
        yield rb.session_dir(), stack


_FACTOR = None


def _set_factor(k: int) -> None:
    global _FACTOR
    _FACTOR = k


def _scaled(x: int) -> tuple[int, int]:
    if x == 13:
        raise ConfigError("job 13: a bad input (raised in a Ray worker)")
    if x == 14:
        raise DataError("/data/14.bin", "a bad file (raised in a Ray worker)")
    return x * _FACTOR, os.getpid()


def test_results_in_job_order_with_initializer_and_progress(ray_session):
    seen = []
    out = run_jobs(_scaled, list(range(8)), 2, initializer=_set_factor, initargs=(3,), executor="ray",
                   progress=lambda d, n, w: seen.append((d, n, w)), what="tiny")
    assert [v for v, _ in out] == [3 * x for x in range(8)]
    assert all(pid != os.getpid() for _, pid in out)  # ran in Ray workers, not here
    assert seen == [(k, 8, "tiny") for k in range(1, 9)]


def test_a_job_error_reaches_the_caller_as_itself(ray_session):
    with pytest.raises(ConfigError, match="job 13: a bad input"):
        run_jobs(_scaled, [1, 13, 2], 2, initializer=_set_factor, initargs=(1,), executor="ray")
    with pytest.raises(DataError, match="/data/14.bin: a bad file") as e:
        run_jobs(_scaled, [14], 1, initializer=_set_factor, initargs=(1,), executor="ray")
    assert e.value.path == "/data/14.bin" and e.value.problem.startswith("a bad file")


def _env_and_nice(_) -> tuple[str | None, int, str]:
    import ray

    return os.environ.get("KITTI_LANG_PROFILE"), os.nice(0), ray.get_runtime_context().get_node_id()


def test_tasks_carry_the_environment_and_run_as_nice_as_the_caller(ray_session, monkeypatch):
    """No runtime_env (it would make Ray replace its prestarted workers): the forwarded variables travel with
    each task, so they follow the caller between runs on one instance (a sweep's realism profiles); the workers
    run at the caller's niceness (Ray's default adds 15: starved workers on a loaded machine)."""
    monkeypatch.setenv("KITTI_LANG_PROFILE", "kitti")
    out = run_jobs(_env_and_nice, range(4), 2, executor="ray")
    assert {o[0] for o in out} == {"kitti"} and {o[1] for o in out} == {os.nice(0)}
    import ray

    assert {o[2] for o in out} == {ray.get_runtime_context().get_node_id()}  # the session's instance
    monkeypatch.delenv("KITTI_LANG_PROFILE")
    assert {o[0] for o in run_jobs(_env_and_nice, range(4), 2, executor="ray")} == {None}


@pytest.mark.slow
def test_tiny_sweep_on_ray_is_byte_identical_to_one_job(ray_session, tmp_path, capsys):
    args = ["sweep", "--seqs", "04", "--angles", "0,40", "--lateral", "0,1.5", "--models", "cnn-d,ed", "--seeds", "1"]
    code, _, err = run_cli(capsys, *args, "--jobs", "1", "--out", str(tmp_path / "local"))
    assert code == 0, err
    code, out, err = run_cli(capsys, *args, "--jobs", "2", "--executor", "ray", "--out", str(tmp_path / "ray"))
    assert code == 0, err
    a, b = (tmp_path / "local" / "table6.csv").read_bytes(), (tmp_path / "ray" / "table6.csv").read_bytes()
    assert len(a.splitlines()) > 8 and a == b
    assert "sweep (sequence x model)" in err  # the progress bar, as locally


def test_shutdown_leaves_no_ray_process(ray_session):
    ray_session, stack = ray_session
    assert ray_session and Path(ray_session).is_dir()

    def ray_processes() -> list[int]:
        found = []
        for p in Path("/proc").iterdir():
            if p.name.isdigit() and int(p.name) != os.getpid():
                try:
                    if ray_session.encode() in (p / "cmdline").read_bytes():
                        found.append(int(p.name))
                except OSError:
                    pass
        return found

    assert ray_processes(), "the local instance runs its processes with the session folder on the command line"
    stack.close()  # the end of the session stops its private instance
    deadline = time.time() + 20
    while ray_processes() and time.time() < deadline:
        time.sleep(0.5)
    assert ray_processes() == []
