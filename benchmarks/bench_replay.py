"""Per-step cost of the closed loop (query + BEV, WGN, plan, controller), without recording.

    python benchmarks/bench_replay.py [--seq 00] [--model cnn-d] [--routes N]

Runs the annotated routes of a sequence (its twin when no real KITTI is present) and prints median / p90
per stage and for the whole step, in ms, and the rate against KITTI's 10 Hz. The target is a median step
of at most 20 ms on 2 cores. The header prints CPU count and load: timings depend on what else runs.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seq", default="00")
    ap.add_argument("--model", default="cnn-d")
    ap.add_argument("--routes", type=int, default=3, help="how many annotated routes to drive")
    args = ap.parse_args()

    from kitti_lang.mapdb import MapDB
    from kitti_lang.replay.annotations import load_annotations
    from kitti_lang.replay.loop import ReplaySettings, run_episode
    from kitti_lang.replay.run import task_from_route
    from kitti_lang.sources import open_sequence
    from kitti_lang.waypoint import WaypointPredictor

    seq, info = open_sequence(args.seq)
    db = MapDB.for_sequence(seq, info, poses="gt")
    pred = WaypointPredictor.load(args.model)
    ann = load_annotations(seq.seq)
    v2w = seq.velo2world("gt")
    recs, wall, steps, ok = [], 0.0, 0, 0
    for route in ann.routes[: args.routes]:
        t0 = time.perf_counter()
        res = run_episode(db, pred, task_from_route(route, v2w), ReplaySettings())
        wall += time.perf_counter() - t0
        steps += res.steps
        ok += res.success
        recs.extend(res.records)
    ms = {k: np.array([r[k] for r in recs]) for k in ("ms_bev", "ms_wgn", "ms_plan")}
    ms["step (bev+wgn+plan)"] = ms["ms_bev"] + ms["ms_wgn"] + ms["ms_plan"]
    print(f"# replay step cost: {info.describe()}; model {args.model}; {len(recs)} steps over "
          f"{min(args.routes, len(ann.routes))} routes ({ok} succeeded)")
    print(f"# cpus {os.cpu_count()}, load {os.getloadavg()[0]:.1f}")
    print(f"{'stage':24s} {'median ms':>10s} {'p90 ms':>8s}")
    for k, v in ms.items():
        print(f"{k:24s} {np.median(v):10.2f} {np.percentile(v, 90):8.2f}")
    whole = 1e3 * wall / max(steps, 1)
    print(f"{'whole loop (incl. pointer, controller, judge)':24s} {whole:10.2f} {'':>8s}  -> {1e3 / whole:.0f} Hz vs KITTI 10 Hz")


if __name__ == "__main__":
    main()
