"""Scale-out benchmark: the same Table VI sweep with local --jobs 1 / --jobs 2 and on Ray with 1 / 2 workers on
this machine, the overhead of Ray, and an on-paper extrapolation to N machines from the measured job times.
With --twins, also the build time of every twin 00-21 (every 10th frame, from an empty cache).

    python benchmarks/bench_ray.py                      # sweep of 00-03 (the Table VI command), 4 runs + profile
    python benchmarks/bench_ray.py --seqs 04 --quick    # a small sweep (angles 0,30; one lateral offset)
    python benchmarks/bench_ray.py --twins              # only the twin build times (00-21)
    python benchmarks/bench_ray.py --record reports/bench-ray.md   # also write the output there, with the commit
    python benchmarks/bench_ray.py --runs jobs2,ray2 --repeat 2   # only the target's pair, alternating, twice


Every sweep run is the real command (`kitti-lang sweep ...`) in a fresh process, timed from outside, so Ray's
start-up and the workers' imports are counted as a user sees them; the worlds and map databases are in the
cache before the first run (a warm-up builds them: the sweep's own `prepare` in this process), so every run
does the same work. The table6.csv files of all runs are compared byte for byte. `--runs` picks some of the
four runs and `--repeat N` runs them N times, alternating (a shared machine's load drifts; the verdict uses
the median of each). With run jobs1 or jobs2 among them, the profile runs the same jobs in this process, one by
one, to get the serial part (loading the worlds and databases, writing the report) and each job's time; the
extrapolation puts those jobs on N machines x C cores in the order run_jobs hands them out (each job to the first
free core). The command's start-up comes from the jobs1 run, else from jobs2 (its wall time less the jobs'
makespan on 2 cores and the serial part); Ray's overhead per job from ray1 against jobs1, else ray2 against jobs2.

The machine may be shared with other work: the load average before each run is printed beside it, and CPU
seconds (which depend much less on the load) are printed for the twin builds.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _tee import Tee

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))


def load() -> str:
    return "%.1f" % os.getloadavg()[0]


def cli() -> list[str]:
    exe = Path(sys.executable).with_name("kitti-lang")
    return [str(exe)] if exe.is_file() else [sys.executable, "-m", "kitti_lang.cli"]


def sweep_args(a) -> list[str]:
    return ["sweep", "--seqs", a.seqs, "--models", a.models, "--angles", a.angles, "--lateral", a.lateral,
            "--seeds", str(a.seeds)]


def timed(cmd: list[str], env: dict) -> tuple[float, float]:
    """Wall and CPU seconds (this child and its children) of a command."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode:
        sys.exit(f"failed ({p.returncode}): {' '.join(cmd)}\n{p.stderr[-3000:]}")
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def profile(a) -> dict:
    """The sweep's parts in this process: serial (prepare, report) and each (sequence, model) job."""
    from kitti_lang.eval import ray_backend
    from kitti_lang.eval.report import sweep_markdown, sweep_plot
    from kitti_lang.eval.sweep import SweepSettings, prepare, summarise, sweep_job

    st = SweepSettings(seqs=a.seqs.split(","), models=a.models.split(","), angles=[float(x) for x in a.angles.split(",")],
                       lateral=[float(x) for x in a.lateral.split(",")], seeds=a.seeds)
    t0 = time.perf_counter()
    prepare(st, None)
    t_prepare = time.perf_counter() - t0
    import pandas as pd

    jobs, rows = [], []
    for seq in st.seqs:
        for m in st.models:
            t0 = time.perf_counter()
            r, _ = sweep_job((seq, m, st.model_dump(mode="json"), None, None))
            jobs.append((f"{seq}/{m}", time.perf_counter() - t0, len(r)))
            rows.extend(r)
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as d:
        df = pd.DataFrame(rows)
        df.to_csv(Path(d) / "table6.csv", index=False)
        summ = summarise(df)
        (Path(d) / "table6.md").write_text(sweep_markdown(summ, "bench", st.model_dump(mode="json"), {}, {}))
        sweep_plot(summ, Path(d) / "table6.png")
    t_report = time.perf_counter() - t0
    t0 = time.perf_counter()
    ray_backend.start_local(2)
    t_ray_start = time.perf_counter() - t0
    t0 = time.perf_counter()
    ray_backend.shutdown()
    t_ray_stop = time.perf_counter() - t0
    return {"prepare": t_prepare, "report": t_report, "jobs": jobs, "ray_start": t_ray_start, "ray_stop": t_ray_stop}


def makespan(times: list[float], slots: int, per_job: float = 0.0) -> float:
    """Jobs handed out in order, each to the first free slot (as run_jobs does)."""
    free = [0.0] * slots
    for t in times:
        k = min(range(slots), key=free.__getitem__)
        free[k] += t + per_job
    return max(free)


RUNS = {"jobs1": ("local --jobs 1", ["--jobs", "1"]), "jobs2": ("local --jobs 2", ["--jobs", "2"]),
        "ray1": ("ray, 1 worker (--executor ray --jobs 1)", ["--executor", "ray", "--jobs", "1"]),
        "ray2": ("ray, 2 workers (--executor ray --jobs 2)", ["--executor", "ray", "--jobs", "2"])}


def warm_up(a) -> None:
    """Build the worlds and map databases the sweep reads into the cache (the sweep's own first step)."""
    from kitti_lang.eval.profiles import parse_profiles, under_profile
    from kitti_lang.eval.sweep import SweepSettings, prepare

    st = SweepSettings(seqs=a.seqs.split(","), models=a.models.split(","), angles=[float(x) for x in a.angles.split(",")],
                       lateral=[float(x) for x in a.lateral.split(",")], seeds=a.seeds)
    with under_profile(parse_profiles("")[0]):  # as `sweep` without --profiles
        prepare(st, None)


def median(xs: list[float]) -> float:
    xs = sorted(xs)
    return (xs[(len(xs) - 1) // 2] + xs[len(xs) // 2]) / 2


def bench_sweep(a) -> None:
    env = dict(os.environ, PYTHONPATH=str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    out = Path(tempfile.mkdtemp(prefix="bench-ray-"))
    base = cli() + sweep_args(a)
    keys = [k.strip() for k in a.runs.split(",") if k.strip()]
    bad = [k for k in keys if k not in RUNS]
    if bad or not keys:
        sys.exit(f"--runs {a.runs!r}: expected some of {', '.join(RUNS)}")
    print(f"machine: {os.cpu_count()} CPUs; sweep: {' '.join(sweep_args(a))}; runs {', '.join(keys)} x {a.repeat}",
          flush=True)
    print("warm-up (builds missing worlds / map databases into the cache) ...", flush=True)
    warm_up(a)
    res, tables = [], []
    for rep in range(a.repeat):
        for key in keys:
            name, extra = RUNS[key]
            la = load()
            print(f"run: {name} ...", flush=True)
            k = len(res)
            wall, cpu = timed(base + extra + ["--out", str(out / f"run{k}")], env)
            res.append((key, name, wall, cpu, la))
            tables.append((out / f"run{k}" / "table6.csv").read_bytes())
    identical = [t == tables[0] for t in tables]
    shutil.rmtree(out, ignore_errors=True)
    med = {k: median([w for kk, _, w, _, _ in res if kk == k]) for k in keys}
    ref = med.get("jobs2", med[keys[0]])

    print(f"\n{'run':<42} {'wall s':>8} {'CPU s':>8} {'vs --jobs 2':>12} {'table6.csv':>14} {'load':>6}")
    for (_, name, wall, cpu, la), b in zip(res, identical):
        print(f"{name:<42} {wall:8.1f} {cpu:8.1f} {100 * (wall / ref - 1):+11.1f}% {'identical' if b else 'DIFFERENT':>14} {la:>6}")
    if a.repeat > 1:
        print("median: " + ", ".join(f"{RUNS[k][0]} {med[k]:.1f} s" for k in keys))
    if "jobs2" in med and "ray2" in med:
        print(f"\ntarget: ray with 2 workers within 15 % of --jobs 2 (measured {100 * (med['ray2'] / med['jobs2'] - 1):+.1f} %, "
              f"{med['ray2'] - med['jobs2']:+.1f} s{', medians' if a.repeat > 1 else ''}); identical table6.csv: "
              f"{'yes' if all(identical) else 'NO'}")
    else:
        print(f"\nidentical table6.csv: {'yes' if all(identical) else 'NO'} (the target needs runs jobs2 and ray2)")
    if "jobs2" not in med and "jobs1" not in med:
        print("(profile and extrapolation: with run jobs1 or jobs2)")
        return
    print("profile (the same jobs in this process) ...", flush=True)
    la_prof = load()
    prof = profile(a)
    jt = [t for _, t, _ in prof["jobs"]]
    n = len(jt)
    serial = prof["prepare"] + prof["report"]
    ray_se = prof["ray_start"] + prof["ray_stop"]
    if "jobs1" in med:
        t1, how = med["jobs1"], "measured"
    else:  # from --jobs 2: its start-up is what is left of its wall time after the serial part and the jobs
        t2 = med["jobs2"]
        t1, how = t2 - makespan(jt, 2) + sum(jt), "estimated from --jobs 2 (no jobs1 run)"
    if "ray1" in med and "jobs1" in med:
        ray_job, ray_how = max(0.0, (med["ray1"] - med["jobs1"] - ray_se) / n), "ray 1 worker - jobs 1 - start/stop, / jobs"
    elif "ray2" in med and "jobs2" in med:
        ray_job = max(0.0, 2 * (med["ray2"] - med["jobs2"] - ray_se) / n)
        ray_how = "2 x (ray 2 workers - jobs 2 - start/stop) / jobs"
    else:
        ray_job, ray_how = 0.0, "not measured (no ray run beside its local one): 0"
    print(f"\nprofile in one process (load {la_prof}): prepare (open worlds, map databases) {prof['prepare']:.1f} s, "
          f"report {prof['report']:.1f} s, {n} jobs {sum(jt):.1f} s (largest {max(jt):.1f} s: "
          f"{max(prof['jobs'], key=lambda j: j[1])[0]}); Ray start {prof['ray_start']:.1f} s, stop {prof['ray_stop']:.1f} s "
          f"(in the sweep the start overlaps prepare); Ray overhead per job ({ray_how}) {ray_job:.2f} s")
    print("jobs: " + ", ".join(f"{k} {t:.1f} s ({r} rows)" for k, t, r in prof["jobs"]))
    fixed = t1 - serial - sum(jt)  # process start-up and imports of the command itself
    print(f"\nextrapolation on paper for N machines x 2 cores (Ray, a shared cache folder), from the measured job "
          f"times: serial part = command start-up {max(fixed, 0):.1f} s (jobs 1 wall {t1:.1f} s, {how}) + prepare + "
          f"report {serial:.1f} s + Ray start/stop {ray_se:.1f} s; the jobs as run_jobs hands them out, + "
          f"{ray_job:.2f} s each")
    print(f"{'machines':>8} {'cores':>6} {'jobs part s':>12} {'total s':>9} {'speed-up vs jobs 1':>19} {'serial share':>13}")
    for N in (1, 2, 4, 8, 16):
        cores = 2 * N
        part = makespan(jt, cores, ray_job)
        tot = max(fixed, 0) + serial + ray_se + part
        print(f"{N:>8} {cores:>6} {part:12.1f} {tot:9.1f} {t1 / tot:18.2f}x {100 * (tot - part) / tot:12.0f}%")
    print(f"(no more than {n} cores help: a sweep has one job per sequence and model; the largest job, "
          f"{max(jt):.1f} s, bounds the jobs part)")


def bench_twins(a) -> None:
    """Every twin 00-21 at every 10th frame, from an empty cache, one after another (each as ensure_twin builds
    it: its scans cast by one worker process per CPU)."""
    seqs = [f"{i:02d}" for i in range(22)] if a.twin_seqs == "all" else a.twin_seqs.split(",")
    code = ("import sys, time; from kitti_lang.synth.build import ensure_twin; t=time.perf_counter(); "
            "r=ensure_twin(sys.argv[1]); print(time.perf_counter()-t); print(r)")
    rows = []
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, KITTI_LANG_CACHE=cache, PYTHONPATH=str(REPO))
        for s in seqs:
            la = load()
            wall, cpu = timed([sys.executable, "-c", code, s], env)
            n = len(list(next(Path(cache, "twins").glob(f"{s}-*")).glob(f"sequences/{s}/velodyne/*.bin")))
            rows.append((s, n, wall, cpu, la))
            print(f"twin {s}: {n} scans, {wall:.1f} s wall, {cpu:.1f} s CPU (load {la})", flush=True)
            shutil.rmtree(next(Path(cache, "twins").glob(f"{s}-*")))
    print(f"\n{'twin':>4} {'scans':>6} {'wall s':>8} {'CPU s':>7} {'wall <= 60 s':>13} {'CPU <= 60 s':>12} {'load':>6}")
    for s, n, wall, cpu, la in rows:
        print(f"{s:>4} {n:>6} {wall:8.1f} {cpu:7.1f} {'yes' if wall <= 60 else 'no':>13} "
              f"{'yes' if cpu <= 60 else 'no':>12} {la:>6}")
    print("On 2 free cores a build takes between CPU/2 (the scans are cast by 2 processes) and CPU seconds (the world "
          "is built on one core), so CPU <= 60 s means <= 60 s wall without other load; wall depends on the load.")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seqs", default="00,01,02,03")
    ap.add_argument("--models", default="cnn-d,ed,ed-nosem")
    ap.add_argument("--angles", default="0,10,20,30,40,50,60")
    ap.add_argument("--lateral", default="0,-1.5,1.5")
    ap.add_argument("--seeds", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="angles 0,30 and one lateral offset")
    ap.add_argument("--runs", default=",".join(RUNS), help="which runs, of " + ", ".join(RUNS))
    ap.add_argument("--repeat", type=int, default=1, help="run them this many times, alternating (medians)")
    ap.add_argument("--twins", action="store_true", help="only the twin build times")
    ap.add_argument("--twin-seqs", default="all", help="with --twins: which twins (default all, 00-21)")
    ap.add_argument("--record", default=None, help="also write the output (a markdown page naming the command, "
                    "commit, versions and load) to this file")
    a = ap.parse_args()
    if a.quick:
        a.angles, a.lateral = "0,30", "0"
    if a.record:
        from kitti_lang.safeio import check_output_file

        check_output_file(Path(a.record), "--record", (".md",))  # before the runs
    tee = Tee(sys.stdout)
    sys.stdout = tee
    started = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    try:
        if a.twins:
            bench_twins(a)
        else:
            bench_sweep(a)
    finally:
        sys.stdout = tee.out
    if a.record:
        record(Path(a.record), tee.text(), started)


def record(path: Path, text: str, started: str) -> None:
    from kitti_lang.provenance import git_commit, versions
    from kitti_lang.safeio import atomic_write_text

    v = versions()
    cmd = "python benchmarks/bench_ray.py " + " ".join(sys.argv[1:])
    page = (f"# Ray scale-out benchmark (`benchmarks/bench_ray.py`)\n\n"
            f"Written by `{cmd}` at commit `{git_commit() or 'unknown'}`, started {started}, on {os.cpu_count()} "
            f"CPUs (load average before each run in the table: the machine may have been shared). Versions: "
            + ", ".join(f"{k} {v[k]}" for k in v) + f"; ray {_ray_version()}.\n\n```\n{text.rstrip()}\n```\n")
    atomic_write_text(path, page)
    print(f"recorded in {path}")


def _ray_version() -> str:
    try:
        import ray

        return ray.__version__
    except ImportError:
        return "not installed"


if __name__ == "__main__":
    main()
