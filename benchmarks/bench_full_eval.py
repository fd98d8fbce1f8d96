"""Full-evaluation time (issue 16: <= 10 minutes on 2 cores): Table VI on 00-03 with all three models, Tables
IV/V (town1, town2, all three models) and the route benchmark in the unseen-seed towns (cnn-d, seeds 7, 11,
23, 31, 42), each part the real command in a fresh process, timed from outside, run one after the other.

    python benchmarks/bench_full_eval.py                       # the three parts, --jobs 2, local executor
    python benchmarks/bench_full_eval.py --executor ray        # the same on a private local Ray instance
    python benchmarks/bench_full_eval.py --profiles clean,kitti   # as `make reports` runs sweep and benchmark
    python benchmarks/bench_full_eval.py --quick               # a smoke test of the tool (not the full evaluation)
    python benchmarks/bench_full_eval.py --record reports/bench-full-eval.md   # also the page and its .json

The outputs go to a temporary folder (reports/ is left alone). The worlds and map databases are read from the
cache as found (KITTI_LANG_CACHE): a part that finds one missing builds it, and the time includes that build;
the table says whether the cache already held everything (`cache warm`), judged by a quick check before the
runs. With --record, the page (command, commit, versions, load) and a JSON record beside it are written;
`reports/summary.md` shows the measured total from that JSON (kitti_lang.eval.report.write_summary).

The machine may be shared: the load average before each part is printed beside it, and CPU seconds (this
command's children: the CLI and its worker processes; Ray's own daemons are not counted) beside the wall time.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

from _tee import Tee
from bench_ray import REPO, _ray_version, cli, load, timed

TARGET_S = 600.0
UNSEEN_SEEDS = (7, 11, 23, 31, 42)


def parts(a, out: Path) -> list[tuple[str, list[list[str]]]]:
    """(name, commands) of each part of the full evaluation."""
    run = ["--jobs", str(a.jobs)] + (["--executor", a.executor] if a.executor != "local" else [])
    prof = ["--profiles", a.profiles] if a.profiles else []
    sweep = ["sweep", "--seqs", "00,01,02,03", "--models", "cnn-d,ed,ed-nosem"]
    bench = ["benchmark", "--towns", "town1,town2", "--models", "cnn-d,ed,ed-nosem"]
    seeds = UNSEEN_SEEDS
    if a.quick:
        sweep += ["--angles", "0,30", "--lateral", "0"]
        bench = ["benchmark", "--towns", "town2", "--models", "cnn-d"]
        seeds = seeds[:1]
    return [("Table VI: sweep of 00-03, cnn-d, ed, ed-nosem", [sweep + run + prof + ["--out", str(out / "sweep")]]),
            ("Tables IV/V: benchmark " + bench[2] + ", " + bench[4],
             [bench + run + prof + ["--out", str(out / "benchmark")]]),
            ("unseen-seed towns: benchmark cnn-d, seeds " + ", ".join(map(str, seeds)),
             [["benchmark", "--models", "cnn-d", "--town-seed", ",".join(map(str, seeds))] + run
              + ["--out", str(out / "unseen")]])]


def cache_warm(a_profiles: str = "") -> bool:
    """Whether the cache holds the twins of 00-03 (the largest builds a first run would add)."""
    from kitti_lang.synth.build import _resolve_twin_profile, cache_dir, twin_key
    from kitti_lang.eval.profiles import parse_profiles
    from kitti_lang.synth.profiles import resolve_profile_name

    try:
        names = parse_profiles(a_profiles)  # as sweep resolves --profiles
        return all((cache_dir() / "twins" / f"{s}-{twin_key(s, 10, 0, _resolve_twin_profile(prof, s, 0))}").is_dir()
                   for p in names for prof in [resolve_profile_name(p, kind="twin")] for s in ("00", "01", "02", "03"))
    except Exception:  # noqa: BLE001 - a guess for the table, never a reason to fail
        return False


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--executor", default="local", choices=("local", "ray"))
    ap.add_argument("--profiles", default="", help="--profiles of sweep and benchmark (default: the default profile)")
    ap.add_argument("--quick", action="store_true", help="a smoke test: a small sweep, one town, one seed")
    ap.add_argument("--record", default=None, help="also write the output to this markdown page, and a .json "
                    "record beside it (read by summary.md)")
    a = ap.parse_args()
    if a.record:
        from kitti_lang.safeio import check_output_file

        check_output_file(Path(a.record), "--record", (".md",))  # before the runs
    tee = Tee(sys.stdout)
    sys.stdout = tee
    started = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    env = dict(os.environ, PYTHONPATH=str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    out = Path(tempfile.mkdtemp(prefix="bench-full-eval-"))
    rows = []
    try:
        warm = cache_warm(a.profiles)
        print(f"machine: {os.cpu_count()} CPUs; --jobs {a.jobs}, executor {a.executor}, profiles "
              f"{a.profiles or 'default'}{', QUICK (not the full evaluation)' if a.quick else ''}; cache warm: "
              f"{'yes' if warm else 'no (the first part builds the twins)'}", flush=True)
        for name, cmds in parts(a, out):
            la = load()
            print(f"run: {name} ...", flush=True)
            wall = cpu = 0.0
            for c in cmds:
                w, u = timed(cli() + c, env)
                wall, cpu = wall + w, cpu + u
            rows.append({"part": name, "commands": ["kitti-lang " + " ".join(c[:-2]) for c in cmds],
                         "wall_s": round(wall, 1), "cpu_s": round(cpu, 1), "load": float(la)})
        total = sum(r["wall_s"] for r in rows)
        print(f"\n{'part':<58} {'wall s':>8} {'CPU s':>8} {'load':>6}")
        for r in rows:
            print(f"{r['part']:<58} {r['wall_s']:8.1f} {r['cpu_s']:8.1f} {r['load']:6.1f}")
        print(f"{'full evaluation':<58} {total:8.1f} {sum(r['cpu_s'] for r in rows):8.1f}")
        met = total <= TARGET_S
        cpu = sum(r["cpu_s"] for r in rows)
        print(f"\ntarget: full evaluation <= {TARGET_S / 60:.0f} min on 2 cores: measured {total / 60:.1f} min "
              f"({'met' if met else 'NOT met'}{'; quick run, not the full evaluation' if a.quick else ''}; load "
              f"{min(r['load'] for r in rows):.1f}-{max(r['load'] for r in rows):.1f})")
        print(f"CPU time {cpu:.0f} s: on 2 free cores no less than {cpu / 2 / 60:.1f} min (CPU / 2; the load does not "
              f"change it much)")
        print("commands (each with --out in a temporary folder):")
        for r in rows:
            for c in r["commands"]:
                print(f"  {c}")
    finally:
        sys.stdout = tee.out
        shutil.rmtree(out, ignore_errors=True)
    if a.record:
        record(Path(a.record), tee.text(), started, a, rows, warm)


def record(path: Path, text: str, started: str, a, rows: list[dict], warm: bool) -> None:
    from kitti_lang.provenance import git_commit, versions
    from kitti_lang.safeio import atomic_write_text

    v = versions()
    commit = git_commit() or "unknown"
    cmd = "python benchmarks/bench_full_eval.py " + " ".join(sys.argv[1:])
    total = sum(r["wall_s"] for r in rows)
    page = (f"# Full-evaluation time (`benchmarks/bench_full_eval.py`)\n\n"
            f"Written by `{cmd}` at commit `{commit}`, started {started}, on {os.cpu_count()} CPUs (load average "
            f"before each part in the table: the machine may have been shared). Versions: "
            + ", ".join(f"{k} {v[k]}" for k in v) + f"; ray {_ray_version()}.\n\n```\n{text.rstrip()}\n```\n")
    atomic_write_text(path, page)
    rec = {"command": cmd, "commit": commit, "started": started, "cpus": os.cpu_count(), "jobs": a.jobs,
           "executor": a.executor, "profiles": a.profiles or "default", "quick": a.quick, "cache_warm": warm,
           "total_s": round(total, 1), "cpu_s": round(sum(r["cpu_s"] for r in rows), 1), "target_s": TARGET_S,
           "parts": rows}
    atomic_write_text(path.with_suffix(".json"), json.dumps(rec, indent=1) + "\n")
    print(f"recorded in {path} and {path.with_suffix('.json')}")


if __name__ == "__main__":
    main()
