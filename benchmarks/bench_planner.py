"""Planner speed and success on synthetic BEVs (straight, parked car, curve, 4-way and T junctions).

    python benchmarks/bench_planner.py [--runs 30] [--space reeds-shepp|dubins|se2] [--set key=value ...]

One row per scenario: median / p90 / max plan time (ms, the whole ``plan()`` call: free space, OMPL, shortcut,
checks), the exact-solution rate, how often the direct steering curve sufficed, RRT* iterations, path length
and reversing length. Runs use seeds 1..N; every path is checked against the inflated grid.
Timings depend on the machine and on what else runs on it: the header prints the CPU count and load.
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np

import _checkout  # noqa: F401 - the checkout's root on sys.path, for tests.fixtures
from kitti_lang.planning import PlannerSettings, free_space, plan, reverse_length
from tests.fixtures.planning_scenarios import scenarios


def _parse_overrides(items: list[str]) -> dict:
    out = {}
    for item in items:
        key, _, value = item.partition("=")
        try:
            out[key] = int(value)
        except ValueError:
            try:
                out[key] = float(value)
            except ValueError:
                out[key] = {"true": True, "false": False}.get(value.lower(), value)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=30)
    ap.add_argument("--space", default=None, choices=["reeds-shepp", "dubins", "se2"])
    ap.add_argument("--set", nargs="*", default=[], metavar="KEY=VALUE", help="PlannerSettings overrides")
    args = ap.parse_args()
    overrides = _parse_overrides(args.set)
    if args.space:
        overrides["state_space"] = args.space
    settings = PlannerSettings(**overrides)
    print(f"# bench_planner: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, "
          f"load {os.getloadavg()[0]:.2f}; {args.runs} seeds per scenario")
    print(f"# settings: {settings.model_dump_json()}")
    sc = scenarios()
    plan(sc[0].bev, sc[0].goal_xy, settings=settings)  # warm-up (imports, first OMPL objects)
    header = (f"{'scenario':14s} {'med ms':>7s} {'p90 ms':>7s} {'max ms':>7s} {'exact':>6s} {'direct':>6s} "
              f"{'iters':>6s} {'len m':>6s} {'rev m':>6s} {'unsafe':>6s}")
    print(header)
    print("-" * len(header))
    all_ms = []
    t0 = time.perf_counter()
    for s in sc:
        fs = free_space(s.bev, settings)
        ms, iters, lengths, rev, exact, direct, unsafe = [], [], [], [], 0, 0, 0
        for seed in range(1, args.runs + 1):
            r = plan(s.bev, s.goal_xy, settings=settings, seed=seed)
            ms.append(r.ms)
            iters.append(r.iterations)
            lengths.append(r.length_m)
            rev.append(reverse_length(r.path))
            exact += r.status == "exact"
            direct += r.method == "direct"
            unsafe += not fs.is_free(r.path[:, :2]).all()
        all_ms += ms
        print(f"{s.name:14s} {np.median(ms):7.1f} {np.percentile(ms, 90):7.1f} {np.max(ms):7.1f} "
              f"{exact / args.runs:6.0%} {direct / args.runs:6.0%} {np.median(iters):6.0f} "
              f"{np.median(lengths):6.1f} {np.mean(rev):6.2f} {unsafe:6d}")
    print("-" * len(header))
    print(f"{'all':14s} {np.median(all_ms):7.1f} {np.percentile(all_ms, 90):7.1f} {np.max(all_ms):7.1f}"
          f"   ({time.perf_counter() - t0:.1f} s total)")


if __name__ == "__main__":
    main()
