"""Inference time of the NLE on CPU: ms per instruction, greedy and beam, one at a time and batched.

    python benchmarks/bench_nle.py [--n 300] [--threads 1] [--repeat 3] [--checkpoint DIR]

Instructions are the first N of the test split regenerated from the checkpoint's config; the full
encoder path is timed (normalisation, no-behaviour check, model), after a warm-up. Both wall time and
the process's CPU time are printed: on a shared machine the CPU time is the better estimate. Each row
is the median of ``--repeat`` passes (and the fastest pass, in brackets).

Greedy decoding of one instruction (or a few) runs ``model.GreedyOne``, the clauses of an instruction
side by side (``language/clauses.py``), compiled with numba (``language/compiled.py``) where numba
imports: the rows "model greedy" and "greedy, whole" (each instruction read as one source: no clause
split, the encoder before clauses). The row "greedy (numpy)" times GreedyOne's numpy decoder (the
reference the kernel compiles, and the fallback without numba) on the same one-at-a-time calls,
"greedy (torch)" the torch decoder, for comparison.

The compiled decoder's first call compiles the kernel, or loads it from numba's cache
(``cache_dir()/numba``); printed separately (``--first-call``, the default): the first
``encode_many`` after loading the encoder, in a fresh process each, with an empty numba cache (cold),
again with the cache that run left (warm), and with the numpy decoder.
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--checkpoint", default=None)
    ap.add_argument("--json", default=None, help="also write the table as JSON (for kitti-lang nle-eval --bench)")
    ap.add_argument("--first-call", action=argparse.BooleanOptionalAction, default=True,
                    help="time the compiled decoder's first call (cold and warm numba cache), in fresh processes")
    args = ap.parse_args()

    import torch

    from kitti_lang.language.corpus import generate
    from kitti_lang.language.encode import NaturalLanguageEncoder
    from kitti_lang.language.settings import NLETrainConfig

    torch.set_num_threads(args.threads)
    load0 = _load()
    # the compiled decoder from the first call (by default an encoder switches to it after COMPILE_AFTER requests)
    greedy = NaturalLanguageEncoder.load(args.checkpoint, beam=1, threads=args.threads, compiled=True)
    greedy_numpy = NaturalLanguageEncoder.load(args.checkpoint, beam=1, threads=args.threads, compiled=False)
    greedy_torch = NaturalLanguageEncoder.load(args.checkpoint, beam=1, threads=args.threads)
    greedy_torch.ONE_BY_ONE_MAX = greedy_torch.SIDE_BY_SIDE_MAX = 0  # always the torch decoder
    whole = NaturalLanguageEncoder.load(args.checkpoint, beam=1, threads=args.threads, clauses=False, compiled=True)
    beam = NaturalLanguageEncoder.load(args.checkpoint, beam=4, threads=args.threads)
    rules = NaturalLanguageEncoder.load(engine="rules")
    cfg = NLETrainConfig(**greedy.meta["config"])
    texts = [e.text for e in generate(cfg.corpus)["test"][: args.n]]
    words = statistics.mean(len(t.split()) for t in texts)

    def one_by_one(enc, items):
        t0, c0 = time.perf_counter(), time.process_time()
        for t in items:
            enc.encode_many([t])
        return 1000 * (time.perf_counter() - t0) / len(items), 1000 * (time.process_time() - c0) / len(items)

    def batched(enc, items):
        t0, c0 = time.perf_counter(), time.process_time()
        enc.encode_many(items)
        return 1000 * (time.perf_counter() - t0) / len(items), 1000 * (time.process_time() - c0) / len(items)

    def repeated(f, enc):
        runs = [f(enc, texts) for _ in range(max(1, args.repeat))]
        wall, cpu = [r[0] for r in runs], [r[1] for r in runs]
        return statistics.median(wall), min(wall), statistics.median(cpu), min(cpu)

    for enc in (greedy, greedy_numpy, greedy_torch, whole, beam):  # warm-up
        enc.encode_many(texts[:10])
        for t in texts[:10]:
            enc.encode_many([t])
    rows = [
        ("model greedy", "1", repeated(one_by_one, greedy)),
        ("greedy (numpy)", "1", repeated(one_by_one, greedy_numpy)),
        ("greedy (torch)", "1", repeated(one_by_one, greedy_torch)),
        ("greedy, whole", "1", repeated(one_by_one, whole)),
        ("model greedy", "all", repeated(batched, greedy)),
        ("model beam 4", "1", repeated(one_by_one, beam)),
        ("model beam 4", "all", repeated(batched, beam)),
        ("rules", "1", repeated(one_by_one, rules)),
    ]
    compiled = greedy._one.compiled
    first = _first_calls(args.checkpoint, args.threads) if args.first_call else None
    print(f"NLE inference, {len(texts)} test instructions (mean {words:.1f} words), torch {torch.__version__}, "
          f"{args.threads} thread(s), {platform.processor() or platform.machine()}")
    print(f"greedy one at a time: {'compiled (numba ' + _numba_version() + ')' if compiled else 'numpy (no numba)'}")
    print("wall = elapsed time; cpu = this process's CPU time (close to wall on an idle machine)")
    print(f"median of {args.repeat} passes [fastest]; load average before: {load0}, after: {_load()}")
    print(f"{'decoder':<14} {'batch':>6} {'wall ms/instr':>20} {'cpu ms/instr':>20}")
    for name, b, (ms, ms_min, cpu, cpu_min) in rows:
        print(f"{name:<14} {b:>6} {ms:>9.3f} [{ms_min:>7.3f}] {cpu:>9.3f} [{cpu_min:>7.3f}]")
    if first:
        print("first encode_many after loading (s, fresh process each): " + ", ".join(f"{k} {v:.2f}" for k, v in first.items()))
    if args.json:
        import json
        import sys

        out = {"command": "python " + " ".join(sys.argv), "n": len(texts), "mean_words": words,
               "threads": args.threads, "repeat": args.repeat, "load_before": load0, "load_after": _load(),
               "compiled": compiled, "numba": _numba_version() if compiled else None, "first_call_s": first,
               "rows": [{"decoder": name, "batch": b, "wall_ms": ms, "wall_ms_min": ms_min, "cpu_ms": cpu,
                         "cpu_ms_min": cpu_min} for name, b, (ms, ms_min, cpu, cpu_min) in rows]}
        from pathlib import Path

        Path(args.json).parent.mkdir(parents=True, exist_ok=True)  # outputs/ does not exist in a fresh clone
        with open(args.json, "w") as f:
            json.dump(out, f, indent=2)


#: run in a fresh process: load the encoder, then time its first encode_many (compile or cache load included)
_FIRST_CALL = """
import sys, time
from kitti_lang.language.encode import NaturalLanguageEncoder
enc = NaturalLanguageEncoder.load(sys.argv[1] or None, threads=int(sys.argv[2]), compiled=sys.argv[3] == "1")
t0 = time.perf_counter()
enc.encode_many(["take the second right and then a left at the traffic light"])
print(time.perf_counter() - t0)
"""


def _first_calls(checkpoint, threads: int) -> dict[str, float]:
    """Seconds of the first encode_many: compiled with an empty numba cache, again with its cache, numpy."""
    import os
    import subprocess
    import sys
    import tempfile

    out = {}
    with tempfile.TemporaryDirectory(prefix="bench-nle-numba-") as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        for name, flag in (("compiled, cold cache", "1"), ("compiled, warm cache", "1"), ("numpy", "0")):
            cmd = [sys.executable, "-c", _FIRST_CALL, str(checkpoint or ""), str(threads), flag]
            out[name] = float(subprocess.run(cmd, env=env, check=True, capture_output=True, text=True).stdout.split()[-1])
    return out


def _numba_version() -> str:
    import numba

    return numba.__version__


def _load() -> str:
    try:
        import os

        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "n/a"


if __name__ == "__main__":
    main()
