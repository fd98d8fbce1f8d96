"""Benchmark of the map database: build speed, query + BEV latency, memory, on sequence-00-size data.

Data: a procedural street world along the real KITTI 00 ground-truth trajectory (3.7 km, 4541 poses):
road with lane markings, parking, sidewalks, terrain, facades, fences, vegetation volumes, poles, signs,
parked and moving cars. A "scan" at frame i draws ~124k points (KITTI size) from the world within 45 m,
with LiDAR-like density (~1/r^2) and 2 cm noise, in the velodyne frame of that pose.

1. build from disk: N scans (+ labels) written in KITTI layout to a temp folder, then ``build_db`` with the
   ground-truth poses (files are in the page cache after writing; say so when reporting).
2. build of the full 00-size database from the same generator in memory (all 4541 frames).
3. queries at random virtual poses near the trajectory (+-2 m, +-20 deg): ``query``, ``bev``, ``occupancy``;
   median of many, in a fresh process whose peak RSS is reported.

Usage: python benchmarks/bench_mapdb.py [--disk-scans 300] [--frames 4541] [--queries 2000] [--workers 2] [--quick]
(the full run synthesises all 4541 scans of 00: minutes; --quick builds a 1000-frame database)
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from kitti_lang.config import bundled_kitti_dir  # noqa: E402
from kitti_lang.data.kitti import KittiSequence  # noqa: E402


# ----------------------------------------------------------------------------------------------------------
# synthetic world along a trajectory
def make_world(velo2world: np.ndarray, seed: int = 0, step: float = 0.5):
    """Labelled world points (M, 3) float32, class (M,) uint16 and the arc sample index of each point,
    sorted by arc sample (so the points near a pose are one slice)."""
    rng = np.random.default_rng(seed)
    P = velo2world[:, :3, 3]
    seg = np.linalg.norm(np.diff(P[:, :2], axis=0), axis=1)
    s = np.r_[0, np.cumsum(seg)]
    ss = np.arange(0, s[-1], step)
    cx, cy, cz = (np.interp(ss, s, P[:, i]) for i in range(3))
    hd = np.arctan2(np.gradient(cy), np.gradient(cx))
    gz = cz - 1.73
    n = len(ss)
    # side structure per 40 m block and side: 0 building, 1 vegetation, 2 fence + terrain
    blocks = rng.integers(0, 3, size=(int(n * step / 40) + 2, 2))
    pts, cls, arc = [], [], []

    def emit(i, lat, along, z, c):
        ca, sa = np.cos(hd[i]), np.sin(hd[i])
        x = cx[i] + ca * along - sa * lat
        y = cy[i] + sa * along + ca * lat
        pts.append(np.stack([x, y, gz[i] + z], 1).astype(np.float32))
        cls.append(np.full(len(x), c, np.uint16) if np.isscalar(c) else c.astype(np.uint16))
        arc.append(np.full(len(x), i, np.int32))

    g = 0.15
    lat_g = np.arange(-12, 12, g)
    for i in range(n):
        along = rng.uniform(0, step, size=(4, len(lat_g)))
        lat = np.broadcast_to(lat_g, along.shape) + rng.uniform(0, g, along.shape)
        a, l = along.ravel(), lat.ravel()
        c = np.select([np.abs(l) < 0.12, np.abs(l) < 4, (l < -4) & (l > -6.2), np.abs(l) < 8],
                      [60 if (i // 6) % 2 else 40, 40, 44, 48], 72)
        emit(i, l, a, rng.normal(0, 0.01, len(l)), c)
        for side, sgn in ((0, 1), (1, -1)):
            kind = blocks[int(i * step / 40), side]
            if kind == 0:  # facade: vertical wall 12 m out, 2-10 m tall
                h = 4 + 6 * ((i * step // 40 + side) % 3) / 2
                zz = np.arange(0, h, g)
                za = np.repeat(zz, 4)
                emit(i, np.full(len(za), sgn * 12.0) + rng.normal(0, 0.03, len(za)), rng.uniform(0, step, len(za)), za, 50)
            elif kind == 1:  # vegetation volume 8-20 m out, bushes and canopy (some over the sidewalk)
                m = 900
                emit(i, sgn * rng.uniform(6.5, 20, m), rng.uniform(0, step, m), rng.uniform(0.0, 6.0, m), 70)
                if i % 16 == 0:
                    zz = np.arange(0, 3, 0.1)
                    emit(i, np.full(len(zz), sgn * 9.0), np.zeros(len(zz)), zz, 71)
            else:  # fence at 8 m with terrain and a few trees behind
                zz = np.repeat(np.arange(0, 1.6, g), 4)
                emit(i, np.full(len(zz), sgn * 8.0), rng.uniform(0, step, len(zz)), zz, 51)
                m = 300
                emit(i, sgn * rng.uniform(8, 30, m), rng.uniform(0, step, m), rng.normal(0, 0.02, m), 72)
        if i % 50 == 0:  # pole with a sign
            zz = np.arange(0, 4, 0.1)
            emit(i, np.full(len(zz), 6.5), np.zeros(len(zz)), zz, 80)
            emit(i, np.full(6, 6.5) + np.arange(6) * 0.1, np.zeros(6), np.full(6, 3.5), 81)
        if i % 23 == 0:  # parked car
            m = 500
            emit(i, rng.uniform(-6, -4.2, m), rng.uniform(0, 4, m), rng.uniform(0, 1.5, m), 10)
        if i % 37 == 0:  # moving car (must be dropped by the map)
            m = 400
            emit(i, rng.uniform(-3.5, -1.5, m), rng.uniform(0, 4, m), rng.uniform(0, 1.5, m), 252)
    return np.concatenate(pts), np.concatenate(cls), np.concatenate(arc), ss


class ScanSynth:
    """KITTI-size scans drawn from the world, in the velodyne frame of each pose."""

    def __init__(self, velo2world: np.ndarray, seed: int = 0, points_per_scan: int = 124_000):
        self.T = velo2world
        self.W, self.C, arc, ss = make_world(velo2world, seed)
        self.start = np.searchsorted(arc, np.arange(len(ss) + 1))
        P = velo2world[:, :3, 3]
        s = np.r_[0, np.cumsum(np.linalg.norm(np.diff(P[:, :2], axis=0), axis=1))]
        self.frame_arc = np.searchsorted(ss, s).clip(0, len(ss) - 1)
        self.n = points_per_scan
        self.seed = seed

    def scan(self, frame: int) -> tuple[np.ndarray, np.ndarray]:
        rng = np.random.default_rng((self.seed, frame))
        i = self.frame_arc[frame]
        a, b = self.start[max(0, i - 90)], self.start[min(len(self.start) - 1, i + 91)]
        W, C = self.W[a:b], self.C[a:b]
        T = self.T[frame]
        local = (W - T[:3, 3].astype(np.float32)) @ T[:3, :3].astype(np.float32)  # world -> velodyne
        r = np.sqrt(np.einsum("ij,ij->i", local, local))
        ok = r < 45
        local, C, r = local[ok], C[ok], r[ok]
        cdf = np.cumsum(1.0 / np.maximum(r, 3.0) ** 2)
        u = (np.arange(self.n) + rng.random(self.n)) * (cdf[-1] / self.n)  # systematic sampling, sorted
        pick = np.minimum(np.searchsorted(cdf, u), len(cdf) - 1)
        pts = np.empty((self.n, 4), np.float32)
        pts[:, :3] = local[pick]
        pts[:, :3] += (rng.random((self.n, 3), dtype=np.float32) - np.float32(0.5)) * np.float32(0.06)
        pts[:, 3] = rng.random(self.n, dtype=np.float32)
        return pts, C[pick]


def write_kitti(root: Path, synth: ScanSynth, frames: range) -> None:
    seq = root / "sequences" / "00"
    (seq / "velodyne").mkdir(parents=True)
    (seq / "labels").mkdir()
    b = bundled_kitti_dir()
    shutil.copy(b / "sequences" / "00" / "calib.txt", seq / "calib.txt")
    shutil.copy(b / "sequences" / "00" / "times.txt", seq / "times.txt")
    (root / "poses").mkdir()
    shutil.copy(b / "poses" / "00.txt", root / "poses" / "00.txt")
    for f in frames:
        pts, c = synth.scan(f)
        pts.tofile(seq / "velodyne" / f"{f:06d}.bin")
        c.astype(np.uint32).tofile(seq / "labels" / f"{f:06d}.label")


# ----------------------------------------------------------------------------------------------------------
def _vm(field: str) -> float:
    """VmHWM / VmRSS of this process in MB (ru_maxrss would include the parent's RSS at fork)."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1]) / 1024
    return float(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss) / 1024


def query_bench(db_path: str, n: int, seed: int) -> dict:
    """Run in a fresh process: open the database, time queries, report peak RSS."""
    from kitti_lang.bev import BevSpec
    from kitti_lang.mapdb import MapDB, perturb

    rss0 = _vm("VmRSS")
    db = MapDB.open(db_path)
    spec = BevSpec()
    rng = np.random.default_rng(seed)
    frames = rng.choice(db.frames, size=n)
    poses = [perturb(db.frame_pose2d(f), rng.uniform(-2, 2), rng.uniform(-2, 2), np.deg2rad(rng.uniform(-20, 20)))
             for f in frames]
    t = time.perf_counter()
    db.bev(*poses[0], spec)  # builds the per-taxonomy column index once
    db.occupancy(*poses[0], spec)
    t_index = time.perf_counter() - t
    out = {"index_s": t_index}
    for name, fn in (("bev", lambda p: db.bev(*p, spec)), ("occupancy", lambda p: db.occupancy(*p, spec)),
                     ("query", lambda p: db.query(*p, spec))):
        ts = []
        for p in poses:
            a = time.perf_counter()
            fn(p)
            ts.append(time.perf_counter() - a)
        ts = np.array(ts) * 1e3
        out[name] = {"median_ms": float(np.median(ts)), "p90_ms": float(np.percentile(ts, 90)),
                     "max_ms": float(ts.max())}
    sizes = [len(db.query(*p, spec)[0]) for p in poses[:200]]
    ci = next(iter(db._columns.values()))
    touched = []
    for p in poses[:200]:
        lo, hi = db.tile_ranges(*p, spec)
        touched.append(int((ci.tile_off[hi] - ci.tile_off[lo]).sum()))
    out["points_in_window_median"] = int(np.median(sizes))
    out["bev_columns_touched_median"] = int(np.median(touched))
    out["rss_start_mb"] = rss0
    out["rss_peak_mb"] = _vm("VmHWM")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--disk-scans", type=int, default=300, help="scans written to disk for the build benchmark")
    ap.add_argument("--frames", type=int, default=4541, help="frames of the 00-size database (4541 = all of 00)")
    ap.add_argument("--queries", type=int, default=2000)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--keep", type=Path, default=None, help="keep the 00-size database in this folder")
    ap.add_argument("--quick", action="store_true", help="100 disk scans, a 1000-frame database, 500 queries")
    ap.add_argument("--_query", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.quick:
        args.disk_scans, args.frames, args.queries = 100, 1000, 500
    if args._query:
        print(json.dumps(query_bench(args._query, args.queries, args.seed)))
        return

    from kitti_lang.mapdb import MapDBSettings, build_db
    from kitti_lang.mapdb.build import BuildPlan, build_from_plan

    load = os.getloadavg()
    print(f"machine: {os.cpu_count()} CPUs, load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} "
          f"(shared machine: other processes compete for the cores)")
    from kitti_lang.data.kitti import read_calib, read_poses
    from kitti_lang.frames import cam2world_to_velo2world

    b = bundled_kitti_dir()
    T = cam2world_to_velo2world(read_poses(b / "poses" / "00.txt"), read_calib(b / "sequences" / "00" / "calib.txt")["Tr"])
    t = time.perf_counter()
    synth = ScanSynth(T, args.seed)
    print(f"world: {len(synth.W):,} labelled points along 3.7 km of 00 ({time.perf_counter() - t:.1f} s to generate)")
    rows = []
    tmp = Path(tempfile.mkdtemp(prefix="bench-mapdb-"))
    try:
        # 1. build from disk
        root = tmp / "kitti"
        t = time.perf_counter()
        write_kitti(root, synth, range(args.disk_scans))
        print(f"wrote {args.disk_scans} scans ({args.disk_scans * 124_000 * 20 / 1e6:.0f} MB with labels) in "
              f"{time.perf_counter() - t:.1f} s")
        seq = KittiSequence(root, "00")
        for w in sorted({1, args.workers}):
            t, c = time.perf_counter(), time.process_time()
            p = build_db(seq, "gt", slice(0, args.disk_scans), db_root=tmp / f"db-disk-{w}", workers=w)
            dt, dc = time.perf_counter() - t, time.process_time() - c
            m = json.loads((p / "meta.json").read_text())
            rows.append((f"build from disk, {w} thread(s), {args.disk_scans} scans", f"{args.disk_scans / dt:.0f} scans/s",
                         f"{dt:.2f} s wall, {dc / args.disk_scans * 1e3:.1f} ms CPU per scan, {m['stats']['voxels']:,} voxels"))
        t = time.perf_counter()
        build_db(seq, "gt", slice(0, args.disk_scans), db_root=tmp / f"db-disk-{args.workers}")
        rows.append(("rebuild, same inputs (cache hit)", f"{(time.perf_counter() - t) * 1e3:.0f} ms", ""))
        shutil.rmtree(root)

        # 2. 00-size database in memory
        frames = np.arange(min(args.frames, len(T)))
        synth_s = [0.0]

        def timed_scan(f):
            a = time.perf_counter()
            r = synth.scan(f)
            synth_s[0] += time.perf_counter() - a
            return r

        plan = BuildPlan(seq="00", poses="gt", frames=frames, velo2world=T, loader=timed_scan,
                         inputs={"bench": "synthetic-00", "seed": args.seed, "frames": len(frames)},
                         source={"kind": "synthetic-bench"})
        t = time.perf_counter()
        dbp = build_from_plan(plan, MapDBSettings(), db_root=args.keep or tmp / "db-00", workers=args.workers)
        dt = time.perf_counter() - t
        m = json.loads((dbp / "meta.json").read_text())
        size = sum(f.stat().st_size for f in dbp.iterdir()) / 1e6
        rows.append((f"build 00-size DB in memory ({len(frames)} scans incl. synthesis)", f"{len(frames) / dt:.0f} scans/s",
                     f"{dt:.1f} s; scan synthesis {synth_s[0]:.0f} s summed over threads; {m['stats']['voxels']:,} voxels, "
                     f"{m['stats']['tiles']:,} tiles, {size:.0f} MB on disk"))
        rows.append(("peak RSS of the build process", f"{_vm('VmHWM'):.0f} MB",
                     f"includes the {synth.W.nbytes / 1e6 + synth.C.nbytes / 1e6:.0f} MB synthetic world"))
        del synth

        # 3. queries in a fresh process
        r = subprocess.run([sys.executable, __file__, "--_query", str(dbp), "--queries", str(args.queries),
                            "--seed", str(args.seed)], capture_output=True, text=True, check=True)
        q = json.loads(r.stdout.strip().splitlines()[-1])
        rows.append(("column index per taxonomy (once per open)", f"{q['index_s'] * 1e3:.0f} ms", "semantic + occupancy"))
        for name in ("bev", "occupancy", "query"):
            rows.append((f"{name}() at a virtual pose, 128x128 @ 0.25 m", f"{q[name]['median_ms']:.2f} ms median",
                         f"p90 {q[name]['p90_ms']:.2f} ms, max {q[name]['max_ms']:.1f} ms, n={args.queries}"))
        rows.append(("points in the window / BEV columns touched", f"{q['points_in_window_median']:,}",
                     f"{q['bev_columns_touched_median']:,} columns"))
        rows.append(("peak RSS of the query process", f"{q['rss_peak_mb']:.0f} MB", f"{q['rss_start_mb']:.0f} MB at start"))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    w0 = max(len(r[0]) for r in rows)
    w1 = max(len(r[1]) for r in rows)
    print(f"\n{'what':<{w0}}  {'result':>{w1}}  notes")
    print("-" * (w0 + w1 + 40))
    for a, b_, c in rows:
        print(f"{a:<{w0}}  {b_:>{w1}}  {c}")


if __name__ == "__main__":
    main()
