"""Synthetic-world benchmark: LiDAR simulation speed, twin build time, and KISS-ICP drift on a twin.

    python benchmarks/bench_synth.py            # all rows (about 3-5 minutes on 2 cores)
    python benchmarks/bench_synth.py --quick    # skip the KISS-ICP drift row
    python benchmarks/bench_synth.py --build-only   # only the twin build rows (clean and kitti profiles)

Rows:
- scans/s at full HDL-64E resolution (64 x 2000 rays) on the world of twin 00, writing excluded:
  one process (open3d casting on all cores) and one worker process per core (how builds run);
  also CPU milliseconds per scan, which does not depend on what else runs on the machine.
- twin 00 at every 10th frame (455 scans, written) built from nothing: a fresh process and a fresh cache,
  under the clean profile (target <= 60 s) and the KITTI-like profile (target <= 30 s, issue 13).
- KISS-ICP (kiss-icp 1.3, voxel 1.0 m, no deskew) on every frame of twin 00's first 450 frames (>300 m),
  KITTI devkit segment metric against the twin's ground truth (the real KITTI poses).

The machine may be shared: the load average before each row is printed with the table.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))


def load() -> str:
    return "%.2f" % os.getloadavg()[0]


def twin00_world():
    from kitti_lang.config import bundled_kitti_dir
    from kitti_lang.data.kitti import read_calib, read_poses
    from kitti_lang.frames import cam2world_to_velo2world
    from kitti_lang.synth.build import sensor_on_ground
    from kitti_lang.synth.scenery import GroundModel, ScenerySettings, build_world
    from kitti_lang.synth.twin import TwinSettings, twin_road_graph

    b = bundled_kitti_dir()
    V = cam2world_to_velo2world(read_poses(b / "poses/00.txt"), read_calib(b / "sequences/00/calib.txt")["Tr"])
    g = twin_road_graph(V, TwinSettings(), 0, {})
    sc = ScenerySettings()
    ground = GroundModel.from_poses(V, g.bounds(margin=sc.ground_reach + 20))
    world = build_world(g, ground, sc, 0, keep_xy=V[:, :2, 3])
    return world, sensor_on_ground(V, ground)[0]


_WORLD = None


def _worker(k, n_workers, frames, poses, q):
    from kitti_lang.synth.lidar import LidarSimulator

    sim = LidarSimulator(_WORLD, nthreads=1)
    sim.scan(poses[frames[k]], 0)  # build the BVH before the clock starts
    q.put(("ready", k))
    c0 = time.process_time()
    n = 0
    for f in frames[k::n_workers]:
        sim.scan(poses[f], f)
        n += 1
    q.put(("done", (n, time.process_time() - c0)))


def bench_multiprocess(world, poses, frames, n_workers):
    import multiprocessing as mp

    global _WORLD
    _WORLD = world
    ctx = mp.get_context("fork")
    q = ctx.Queue()
    ps = [ctx.Process(target=_worker, args=(k, n_workers, frames, poses, q)) for k in range(n_workers)]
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


def bench_single(world, poses, frames):
    from kitti_lang.synth.lidar import LidarSimulator

    sim = LidarSimulator(world)
    pts, _ = sim.scan(poses[0], 0)
    t0, c0 = time.perf_counter(), time.process_time()
    npts = []
    for f in frames:
        p, _ = sim.scan(poses[f], f)
        npts.append(len(p))
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return len(frames) / wall, cpu / len(frames) * 1e3, int(np.median(npts)), sim.spec.n_rays


def bench_twin_build(profile: str = "clean"):
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, KITTI_LANG_CACHE=cache, PYTHONPATH=str(REPO), KITTI_LANG_PROFILE=profile)
        code = "from kitti_lang.synth.build import ensure_twin; print(ensure_twin('00'))"
        t0 = time.perf_counter()
        out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
        wall = time.perf_counter() - t0
        root = Path(out.stdout.strip().splitlines()[-1])
        n = len(list((root / "sequences/00/velodyne").glob("*.bin")))
        size = sum(p.stat().st_size for p in root.rglob("*") if p.is_file()) / 2**30
    return wall, n, size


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
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="skip the KISS-ICP drift row")
    ap.add_argument("--scans", type=int, default=100, help="scans per speed measurement")
    ap.add_argument("--build-only", action="store_true", help="only the twin build rows")
    args = ap.parse_args()
    rows = []
    print(f"machine: {os.cpu_count()} CPUs, python {sys.version.split()[0]}", flush=True)
    # 1. the full build in a fresh process (imports, world, 455 scans, writing) -- first, on a cold cache
    for profile, target in (("clean", "<= 60 s"), ("kitti", "<= 30 s")):
        la = load()
        wall, n, gib = bench_twin_build(profile)
        rows.append((f"twin 00 every 10th frame, profile {profile}, built from nothing (fresh process + cache, writing included)",
                     f"{wall:.1f} s for {n} scans ({gib:.2f} GiB)", target, la))
    if args.build_only:
        _table(rows)
        return
    # 2. simulation speed, writing excluded (workers are forked before this process imports open3d)
    world, poses = twin00_world()
    frames = list(range(0, 4541, max(1, 4541 // args.scans)))[: args.scans]
    la = load()
    n_workers = os.cpu_count() or 1
    rate_mp, cpu_mp = bench_multiprocess(world, poses, frames, n_workers)
    rows.append((f"scans/s, {n_workers} worker processes x 1 thread (as builds run)", f"{rate_mp:.1f} ({cpu_mp:.1f} ms CPU/scan)", ">= 50", la))
    la = load()
    rate, cpu, npts, nrays = bench_single(world, poses, frames)
    rows.append(("scans/s, 1 process, open3d on all cores", f"{rate:.1f} ({cpu:.1f} ms CPU/scan)", "", la))
    rows.append(("rays per scan / median points per scan", f"{nrays:,} / {npts:,}", "real 00: ~124.5k pts", ""))
    rows.append(("world of twin 00: triangles", f"{world.triangle_count():,}", "", ""))
    if not args.quick:
        la = load()
        rep, tb, tk = bench_drift()
        rows.append((f"KISS-ICP on twin 00 frames 0-449 ({rep.path_length_m:.0f} m), translational drift",
                     f"{rep.translation_pct:.2f} % ({rep.n_segments} segments; ATE {rep.ate_rmse_m:.3f} m)", "< 2 %", la))
        rows.append(("  rotational drift / time (build, KISS-ICP)", f"{rep.rotation_deg_per_100m:.3f} deg/100 m / {tb:.0f} s, {tk:.0f} s", "", ""))
    _table(rows)


def _table(rows):
    w = max(len(r[0]) for r in rows)
    print(f"\n{'measure':<{w}}  {'result':<44} {'target':<22} load")
    for r in rows:
        print(f"{r[0]:<{w}}  {r[1]:<44} {r[2]:<22} {r[3]}")


if __name__ == "__main__":
    main()
