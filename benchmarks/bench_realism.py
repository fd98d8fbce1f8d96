"""Benchmark of the realism measurement (kitti_lang.eval.realism.realism_summary): how long a calibration loop
waits for one comparison of a twin with the real drive of 00 (../shared/kitti/drive00, 101 real scans).

Modes, each timed ``--repeat`` times in this process (databases in a temporary folder, scans in the page
cache after the first run; say so when reporting):

- fast: per-scan statistics on every 10th frame, single-scan and map BEVs on the labelled frames 0-2;
- labelled: every statistic on frames 0-2 only, with the occupancy databases of those frames;
- full: every statistic on all 101 frames, occupancy databases of all 101 frames (the report's run).

The twin is built once (cache; ``--profile``) at frames 0-100, or taken from ``--twin-root``; its build is
timed separately (the first run builds it).

Usage: python benchmarks/bench_realism.py [--profile clean] [--twin-root PATH] [--repeat 2] [--modes fast,labelled,full]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from kitti_lang.data.kitti import KittiSequence  # noqa: E402
from kitti_lang.eval.realism import realism_summary, twin_for_frames  # noqa: E402

DRIVE00 = REPO.parent / "shared" / "kitti" / "drive00"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", type=Path, default=DRIVE00, help="real KITTI root (default ../shared/kitti/drive00)")
    ap.add_argument("--profile", default="clean")
    ap.add_argument("--twin-root", type=Path, default=None)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--modes", default="fast,labelled,full")
    a = ap.parse_args()
    real = KittiSequence(a.root, "00")
    t0 = time.perf_counter()
    troot = a.twin_root or twin_for_frames("00", range(101), a.profile)
    t_twin = time.perf_counter() - t0
    twin = KittiSequence(troot, "00")
    rows = []
    for mode in [m.strip() for m in a.modes.split(",") if m.strip()]:
        kw = {"fast": {"fast": True}, "labelled": {"frames": [0, 1, 2]}, "full": {}}[mode]
        times, r = [], None
        for _ in range(a.repeat):
            with tempfile.TemporaryDirectory() as d:
                t = time.perf_counter()
                r = realism_summary(real, twin, db_root=d, **kw)
                times.append(time.perf_counter() - t)
        t = r["targets"]
        rows.append((mode, len(r["frames"]["scan"]), len(r["frames"]["occupancy"]), min(times), max(times),
                     t["single_scan_road_iou"]["value"], t["single_scan_class_l1"]["value"]))
    print(f"realism_summary, profile {a.profile}, twin {troot} (obtained in {t_twin:.1f} s)")
    print(f"{'mode':9s} {'scan frames':>11s} {'occ frames':>10s} {'best s':>7s} {'worst s':>7s} {'road IoU':>8s} {'class L1':>8s}")
    for m, n, o, lo, hi, iou, l1 in rows:
        print(f"{m:9s} {n:11d} {o:10d} {lo:7.2f} {hi:7.2f} {iou:8.3f} {l1:8.3f}")


if __name__ == "__main__":
    main()
