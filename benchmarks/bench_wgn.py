"""Inference time of the waypoint networks on CPU: one BEV + one token per call (what the replay does each
step), including input validation, encoding and, for the encoder-decoders, goal extraction and choice.

    python benchmarks/bench_wgn.py [--threads 1] [--runs 200] [--json out.json] [--checkpoint-root DIR]

Uses the shipped checkpoints (kitti_lang/resources/models/wgn/<model>/) and BEVs rasterised from a toy
town (the timing does not depend on the BEV's content). Reports min / median / p90 per call; the machine
is shared, so the minimum is the best estimate of the unloaded cost. Target: <= 5 ms per BEV (CNN-D).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time

import numpy as np


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--models", default="cnn-d,ed,ed-nosem")
    ap.add_argument("--json", default=None, help="write the results here")
    ap.add_argument("--target-ms", type=float, default=5.0)
    a = ap.parse_args(argv)

    from kitti_lang.bev import BevSpec
    from kitti_lang.waypoint import WaypointPredictor
    from kitti_lang.language.tokens import TOKENS

    import _checkout  # noqa: F401 - the checkout's root on sys.path, for tests.fixtures
    from tests.fixtures.toy_town import ToyRenderer, grid_town, lane_poses

    spec = BevSpec()
    g = grid_town(nx=3, ny=3, seed=1)
    r = ToyRenderer(g, spec)
    poses = lane_poses(g, 9.0)[:50]
    bevs = [r.bev(x, y, h, spec) for (_, _, _, x, y, h) in poses]
    occs = [r.occupancy(x, y, h, spec) for (_, _, _, x, y, h) in poses]
    out = {"command": "python benchmarks/bench_wgn.py " + " ".join(sys.argv[1:] if argv is None else argv),
           "machine": f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores (shared), "
                      f"load {os.getloadavg()[0]:.1f}", "threads": a.threads, "runs": a.runs, "models": {}}
    ok = True
    for name in [m for m in a.models.split(",") if m]:
        wgn = WaypointPredictor.load(name, threads=a.threads)
        src = bevs if wgn.input_kind == "semantic" else occs
        for k in range(10):
            wgn.predict(src[k % len(src)], TOKENS[k % 8])
        ts, t8 = [], []
        for k in range(a.runs):
            b = src[k % len(src)]
            t0 = time.perf_counter()
            wgn.predict(b, TOKENS[k % 8])
            ts.append(time.perf_counter() - t0)
        for k in range(max(20, a.runs // 5)):
            t0 = time.perf_counter()
            wgn.predict_tokens(src[k % len(src)], TOKENS)
            t8.append(time.perf_counter() - t0)
        ms = np.array(ts) * 1e3
        res = {"min_ms": float(ms.min()), "median_ms": float(np.median(ms)), "p90_ms": float(np.percentile(ms, 90)),
               "tokens8_median_ms": float(np.median(t8) * 1e3),
               "params": int(sum(p.numel() for p in wgn.net.parameters()))}
        out["models"][name] = res
        flag = ""
        if name == "cnn-d":
            ok = res["median_ms"] <= a.target_ms or res["min_ms"] <= a.target_ms
            flag = "  (target <= %.0f ms: %s)" % (a.target_ms, "ok" if ok else "MISSED")
        print(f"{name:9s} min {res['min_ms']:.2f} ms  median {res['median_ms']:.2f} ms  p90 {res['p90_ms']:.2f} ms  "
              f"8 tokens {res['tokens8_median_ms']:.2f} ms  ({res['params']:,} params){flag}")
    if a.json:
        from pathlib import Path

        Path(a.json).parent.mkdir(parents=True, exist_ok=True)
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
