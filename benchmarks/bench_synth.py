"""Synthetic-world benchmark: twin build time (issue 13: twin 00 <= 30 s; issue 16: every twin 00-21 <= 60 s, both
at every 10th frame on 2 cores), where a build's time goes, LiDAR simulation speed, and KISS-ICP drift on a twin.

    python benchmarks/bench_synth.py                 # all rows (20-40 minutes on 2 shared cores)
    python benchmarks/bench_synth.py --quick         # twin 00 (clean, kitti) + simulation speed; no 00-21 pass, no drift
    python benchmarks/bench_synth.py --build-only    # only the build rows: twin 00 (clean, kitti) and the 00-21 pass
    python benchmarks/bench_synth.py --build-only --seqs 00,04 --record reports/bench-synth.md

Rows:
- twin 00 at every 10th frame (455 scans, written) built from nothing, as ``ensure_twin`` builds it (a fresh process
  and an empty KITTI_LANG_CACHE: imports, road graph, world, scans cast by ``--jobs`` worker processes and written,
  synth.json), under the clean and the KITTI-like profile (kitti, the twins' default; target <= 30 s, issue 13).
- the same for every twin 00-21 under kitti (target <= 60 s each, issue 16); 00 is the row above, not rebuilt.
  Each build's phases (from its BuildReport: imports, graph, world, scans, the rest), CPU seconds of its process
  tree (much less load-dependent than wall time) and the sha256 of every file it wrote (sequences/, poses/), so
  a record shows whether a change kept the twins byte-identical.
- where a scan's time goes: CPU milliseconds per scan in one process with one thread on the world of twin 00
  (kitti): open3d's RaycastingScene.cast_rays (embree) and the numpy work around it (rays, noise, labels,
  reflectance), and writing the .bin/.label files; scans/s with one worker process per core, as builds run.
- KISS-ICP (kiss-icp 1.3, voxel 1.0 m, no deskew) on every frame of twin 00's first 450 frames (>300 m),
  KITTI devkit segment metric against the twin's ground truth (the real KITTI poses).

The machine may be shared: the 1-minute load average before each build is printed beside it; on 2 free cores a
build takes at least CPU/2 seconds. ``--record FILE.md`` also writes the output there with the commit.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _tee import Tee

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

def load() -> str:
    return "%.2f" % os.getloadavg()[0]


TARGET_00_S = 30.0  # issue 13: a KITTI-like twin of 00, every 10th frame, on 2 cores
TARGET_EACH_S = 60.0  # issue 16: every twin 00-21, every 10th frame, on 2 cores

# the child: ensure_twin into an empty cache, keeping the BuildReport's phases (build_twin is looked up at call time)
_BUILD = """
import json, sys, time
t0 = time.perf_counter()
from kitti_lang.synth import build as b
t_imp = time.perf_counter() - t0
seq, profile, jobs = sys.argv[1], sys.argv[2], int(sys.argv[3]) or None
reps, orig = [], b.build_twin
def keep(*a, **k):
    k.setdefault("workers", jobs)
    reps.append(orig(*a, **k))
    return reps[-1]
b.build_twin = keep
root = b.ensure_twin(seq, frames_step=10, profile=profile)
print(json.dumps({"root": str(root), "import": t_imp, "seconds": reps[0].seconds, "profile": reps[0].profile}))
"""


def tree_sha256(root: Path) -> str:
    """sha256 over every file of a built data root (relative path and bytes, sorted): equal iff byte-identical."""
    h = hashlib.sha256()
    for p in sorted(root.rglob("*")):
        if p.is_file():
            h.update(str(p.relative_to(root)).encode())
            h.update(p.read_bytes())
    return h.hexdigest()[:16]


def bench_twin_build(seq: str, profile: str, jobs: int) -> dict:
    """Build twin ``seq`` (every 10th frame) from nothing in a fresh process and an empty cache."""
    with tempfile.TemporaryDirectory(prefix="bench-synth-") as cache:
        env = dict(os.environ, KITTI_LANG_CACHE=cache, PYTHONPATH=str(REPO))
        env.pop("KITTI_LANG_PROFILE", None)
        la = load()
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        out = subprocess.run([sys.executable, "-c", _BUILD, seq, profile, str(jobs)], env=env, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        if out.returncode:
            sys.exit(f"twin {seq} ({profile}) failed:\n{out.stderr[-3000:]}")
        info = json.loads(out.stdout.strip().splitlines()[-1])
        root = Path(info["root"])
        n = len(list((root / "sequences" / seq / "velodyne").glob("*.bin")))
        gib = sum(p.stat().st_size for p in root.rglob("*") if p.is_file()) / 2**30
        sha = tree_sha256(root)
    sec = info["seconds"]
    phases = {"import": info["import"], "graph": sec["graph"], "world": sec["world"], "scans": sec["scans"]}
    phases["rest"] = max(0.0, wall - sum(phases.values()))  # interpreter start, cache key, synth.json, rename
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return {"seq": seq, "profile": info["profile"], "wall": wall, "cpu": cpu, "scans": n, "gib": gib, "sha": sha,
            "phases": phases, "load": la, "load_after": load()}


def _print_build(b: dict, target: float) -> None:
    ph = b["phases"]
    print(f"twin {b['seq']} ({b['profile']}): {b['scans']} scans, {b['wall']:.1f} s wall, {b['cpu']:.1f} s CPU "
          f"(imports {ph['import']:.1f}, graph {ph['graph']:.1f}, world {ph['world']:.1f}, scans {ph['scans']:.1f}, "
          f"rest {ph['rest']:.1f} s), sha256 {b['sha']}, load {b['load']} -> {b['load_after']}, "
          f"target <= {target:.0f} s: {'met' if b['wall'] <= target else 'NOT met'}", flush=True)


def twin00_world(profile: str = "kitti"):
    """The world of twin 00 under ``profile`` and the poses its scans are cast at, as build_twin makes them."""
    from kitti_lang.data.kitti import read_calib, read_poses
    from kitti_lang.frames import cam2world_to_velo2world
    from kitti_lang.synth.build import _bundled, _resolve_twin_profile, sensor_on_ground
    from kitti_lang.synth.scenery import GroundModel, build_world
    from kitti_lang.synth.twin import twin_road_graph

    prof = _resolve_twin_profile(profile, "00", 0)
    files = _bundled("00")
    V = cam2world_to_velo2world(read_poses(files["poses"]), read_calib(files["calib"])["Tr"])
    sc, lidar = prof.scenery, (None if prof.is_clean else prof.lidar)
    g = twin_road_graph(V, prof.twin, 0, {"kind": "twin", "seq": "00", "seed": 0})
    ground = GroundModel.from_poses(V, g.bounds(margin=sc.ground_reach + 20), fit=sc.ground_fit)
    world = build_world(g, ground, sc, 0, keep_xy=V[:, :2, 3])
    return world, sensor_on_ground(V, ground, getattr(lidar, "mount_pitch", None))[0], lidar


_WORLD = None


def _worker(k, n_workers, frames, poses, lidar, q):
    from kitti_lang.synth.lidar import LidarSimulator, LidarSpec

    sim = LidarSimulator(_WORLD, lidar or LidarSpec(), nthreads=1)
    sim.scan(poses[frames[k]], 0)  # build the BVH before the clock starts
    q.put(("ready", k))
    c0 = time.process_time()
    n = 0
    for f in frames[k::n_workers]:
        sim.scan(poses[f], f)
        n += 1
    q.put(("done", (n, time.process_time() - c0)))


def bench_multiprocess(world, poses, lidar, frames, n_workers):
    import multiprocessing as mp

    global _WORLD
    _WORLD = world
    ctx = mp.get_context("fork")
    q = ctx.Queue()
    ps = [ctx.Process(target=_worker, args=(k, n_workers, frames, poses, lidar, q)) for k in range(n_workers)]
    for p in ps:
        p.start()
    ready = 0
    while ready < n_workers:
        if q.get()[0] == "ready":
            ready += 1
    t0 = time.perf_counter()
    done, cpu, n = 0, 0.0, 0
    while done < n_workers:
        kind, v = q.get()
        if kind == "done":
            done += 1
            n += v[0]
            cpu += v[1]
    wall = time.perf_counter() - t0
    for p in ps:
        p.join()
    return n / wall, cpu / n * 1e3


class _TimedScene:
    """Wraps a RaycastingScene to time cast_rays (CPU seconds of this process)."""

    def __init__(self, scene):
        self.scene, self.cpu = scene, 0.0

    def cast_rays(self, rays, nthreads=0):
        c0 = time.process_time()
        out = self.scene.cast_rays(rays, nthreads=nthreads)
        self.cpu += time.process_time() - c0
        return out


def bench_scan_split(world, poses, lidar, frames) -> dict:
    """CPU ms per scan in one process, one thread: casting, the numpy work around it, writing .bin/.label."""
    from kitti_lang.synth.lidar import LidarSimulator, LidarSpec

    sim = LidarSimulator(world, lidar or LidarSpec(), nthreads=1)
    pts, lab = sim.scan(poses[0], 0)  # the BVH is built on the first cast
    sim.scene = timed = _TimedScene(sim.scene)
    npts = []
    c0 = time.process_time()
    with tempfile.TemporaryDirectory(prefix="bench-synth-w-") as d:
        t_write = 0.0
        for f in frames:
            pts, lab = sim.scan(poses[f], f)
            npts.append(len(pts))
            w0 = time.process_time()
            pts.tofile(Path(d) / f"{f:06d}.bin")
            lab.tofile(Path(d) / f"{f:06d}.label")
            t_write += time.process_time() - w0
    total = time.process_time() - c0
    n = len(frames)
    return {"cast": timed.cpu / n * 1e3, "numpy": (total - timed.cpu - t_write) / n * 1e3, "write": t_write / n * 1e3,
            "points": int(np.median(npts)), "rays": sim.spec.n_rays}


def bench_drift(n_frames=450):
    from kitti_lang.data.kitti import KittiSequence
    from kitti_lang.data.poses import kiss_icp_poses
    from kitti_lang.synth.build import build_twin

    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        build_twin("00", d, slice(0, n_frames, 1))
        t_build = time.perf_counter() - t0
        seq = KittiSequence(d, "00")
        t0 = time.perf_counter()
        _, rep = kiss_icp_poses(seq, use_cache=False)
        t_kiss = time.perf_counter() - t0
    return rep, t_build, t_kiss


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="twin 00 and simulation speed only (no 00-21 pass, no drift)")
    ap.add_argument("--build-only", action="store_true", help="only the build rows (twin 00 clean/kitti, the 00-21 pass)")
    ap.add_argument("--seqs", default="all", help="twins of the pass (kitti profile): all (00-21) or a list, e.g. 00,04")
    ap.add_argument("--jobs", type=int, default=0, help="scan worker processes per build (default 0: as ensure_twin "
                    "builds, one per CPU, at most 4)")
    ap.add_argument("--scans", type=int, default=60, help="scans per simulation speed measurement")
    ap.add_argument("--record", default=None, help="also write the output (a markdown page naming the command, commit, "
                    "versions and load) to this file")
    args = ap.parse_args()
    if args.record:
        from kitti_lang.safeio import check_output_file

        check_output_file(Path(args.record), "--record", (".md",))  # before the runs
    tee = Tee(sys.stdout)
    sys.stdout = tee
    started = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    from kitti_lang.provenance import git_commit

    commit = git_commit() or "unknown"  # the code measured: at the start (a commit made during the run is not it)
    try:
        run(args)
    finally:
        sys.stdout = tee.out
    if args.record:
        record(Path(args.record), tee.text(), started, commit)


def run(args) -> None:
    jobs_txt = str(args.jobs) if args.jobs else f"default ({min(4, os.cpu_count() or 1)} = one per CPU, at most 4)"
    print(f"machine: {os.cpu_count()} CPUs, python {sys.version.split()[0]}; scan worker processes per build: {jobs_txt}",
          flush=True)
    rows = []
    # 1. twin 00, every 10th frame, from nothing: clean, then kitti (the target)
    builds = {}
    for profile, target in (("clean", TARGET_EACH_S), ("kitti", TARGET_00_S)):
        b = builds[profile] = bench_twin_build("00", profile, args.jobs)
        _print_build(b, target)
        rows.append((f"twin 00 every 10th frame, profile {profile} (fresh process + cache, writing included)",
                     f"{b['wall']:.1f} s ({b['cpu']:.1f} s CPU) for {b['scans']} scans ({b['gib']:.2f} GiB)",
                     f"<= {target:.0f} s", "met" if b["wall"] <= target else "NOT met", b["load"]))
    # 2. every twin 00-21 under kitti
    passed = []
    if not args.quick:
        seqs = [f"{i:02d}" for i in range(22)] if args.seqs == "all" else [f"{int(x):02d}" for x in args.seqs.split(",")]
        for s in seqs:
            b = builds["kitti"] if s == "00" else bench_twin_build(s, "kitti", args.jobs)
            if s != "00":
                _print_build(b, TARGET_EACH_S)
            passed.append(b)
        n_met = sum(b["wall"] <= TARGET_EACH_S for b in passed)
        worst = max(passed, key=lambda b: b["wall"])
        rows.append((f"twins {seqs[0]}-{seqs[-1]} ({len(seqs)}) every 10th frame, kitti: met / slowest",
                     f"{n_met} of {len(passed)} <= 60 s; slowest {worst['seq']} {worst['wall']:.1f} s "
                     f"({worst['cpu']:.1f} s CPU)", "each <= 60 s", "met" if n_met == len(passed) else "NOT met",
                     f"{min(float(b['load']) for b in passed):.2f}-{max(float(b['load']) for b in passed):.2f}"))
    # 3. where a scan's time goes, and simulation speed (workers are forked before this process imports open3d)
    if not args.build_only:
        world, poses, lidar = twin00_world("kitti")
        frames = list(range(0, 4541, max(1, 4541 // args.scans)))[: args.scans]
        la = load()
        n_workers = os.cpu_count() or 1
        rate_mp, cpu_mp = bench_multiprocess(world, poses, lidar, frames, n_workers)
        rows.append((f"scans/s (kitti), {n_workers} worker processes x 1 thread (as builds run)",
                     f"{rate_mp:.1f} ({cpu_mp:.1f} ms CPU/scan)", "", "", la))
        la = load()
        sp = bench_scan_split(world, poses, lidar, frames)
        rows.append(("CPU ms per scan (kitti, 1 thread): cast_rays / numpy / write",
                     f"{sp['cast']:.1f} / {sp['numpy']:.1f} / {sp['write']:.1f}", "", "", la))
        rows.append(("rays per scan / median points per scan", f"{sp['rays']:,} / {sp['points']:,}",
                     "real 00: ~121k pts", "", ""))
        rows.append(("world of twin 00 (kitti): triangles", f"{world.triangle_count():,}", "", "", ""))
        del world
        if not args.quick:
            la = load()
            rep, tb, tk = bench_drift()
            rows.append((f"KISS-ICP on twin 00 frames 0-449 ({rep.path_length_m:.0f} m), translational drift",
                         f"{rep.translation_pct:.2f} % ({rep.n_segments} segments; ATE {rep.ate_rmse_m:.3f} m)", "< 2 %",
                         "met" if rep.translation_pct < 2 else "NOT met", la))
            rows.append(("  rotational drift / time (build, KISS-ICP)",
                         f"{rep.rotation_deg_per_100m:.3f} deg/100 m / {tb:.0f} s, {tk:.0f} s", "", "", ""))
    _table(rows)
    if passed:
        _phase_table(list(builds.values()) + [b for b in passed if b["seq"] != "00"], args.jobs)


def _table(rows):
    w = max(len(r[0]) for r in rows)
    print(f"\n{'measure':<{w}}  {'result':<52} {'target':<18} {'met':<8} load")
    for r in rows:
        print(f"{r[0]:<{w}}  {r[1]:<52} {r[2]:<18} {r[3]:<8} {r[4]}")


def _phase_table(builds, jobs: int = 0):
    print("\nwhere the time of each build goes (seconds; scans = worker start, casting, noise/labels, writing; rest = "
          "interpreter start, cache key, synth.json)")
    print(f"{'twin':<4} {'profile':<7} {'scans':>5} {'imports':>7} {'graph':>6} {'world':>6} {'scans s':>7} {'rest':>5} "
          f"{'wall':>6} {'CPU':>6} {'target':>6} {'met':>7} {'load':>5}  sha256 of the files")
    for b in builds:
        ph = b["phases"]
        target = TARGET_00_S if (b["seq"], b["profile"]) == ("00", "kitti") else TARGET_EACH_S
        print(f"{b['seq']:<4} {b['profile']:<7} {b['scans']:>5} {ph['import']:>7.1f} {ph['graph']:>6.1f} "
              f"{ph['world']:>6.1f} {ph['scans']:>7.1f} {ph['rest']:>5.1f} {b['wall']:>6.1f} {b['cpu']:>6.1f} "
              f"{target:>6.0f} {'met' if b['wall'] <= target else 'NOT met':>7} {b['load']:>5}  {b['sha']}")
    how = ("one process, open3d casting on every core" if jobs == 1 else
           f"{jobs} processes" if jobs else "one process per core, at most 4")
    print(f"On 2 free cores a build takes at least CPU/2 s (its scans: {how}; imports, graph and world run on one "
          "core); wall time grows with the load beside it.")


def record(path: Path, text: str, started: str, commit: str) -> None:
    from kitti_lang.provenance import versions
    from kitti_lang.safeio import atomic_write_text

    v = versions()
    cmd = "python benchmarks/bench_synth.py " + " ".join(sys.argv[1:])
    page = (f"# Synthetic-world benchmark (`benchmarks/bench_synth.py`)\n\n"
            f"Written by `{cmd}` at commit `{commit}`, started {started}, on {os.cpu_count()} "
            f"CPUs (1-minute load average before each build in the tables: the machine may have been shared, and wall "
            f"times grow with the load; CPU seconds much less). Versions: " + ", ".join(f"{k} {v[k]}" for k in v)
            + f".\n\n```\n{text.rstrip()}\n```\n")
    atomic_write_text(path, page)
    print(f"recorded in {path}")


if __name__ == "__main__":
    main()
