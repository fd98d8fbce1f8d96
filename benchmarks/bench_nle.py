"""Inference time of the NLE on CPU: ms per instruction, greedy and beam, one at a time and batched.

    python benchmarks/bench_nle.py [--n 300] [--threads 1] [--checkpoint DIR]

Instructions are the first N of the test split regenerated from the checkpoint's config; the full
encoder path is timed (normalisation, no-behaviour check, model), after a warm-up. Both wall time and
the process's CPU time are printed: on a shared machine the CPU time is the better estimate.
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
    ap.add_argument("--checkpoint", default=None)
    args = ap.parse_args()

    import torch

    from kitti_lang.language.corpus import generate
    from kitti_lang.language.encode import NaturalLanguageEncoder
    from kitti_lang.language.train import NLETrainConfig

    torch.set_num_threads(args.threads)
    greedy = NaturalLanguageEncoder.load(args.checkpoint, beam=1, threads=args.threads)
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

    for enc in (greedy, beam):  # warm-up
        enc.encode_many(texts[:10])
    rows = [
        ("model greedy", "1", one_by_one(greedy, texts)),
        ("model greedy", "all", batched(greedy, texts)),
        ("model beam 4", "1", one_by_one(beam, texts)),
        ("model beam 4", "all", batched(beam, texts)),
        ("rules", "1", one_by_one(rules, texts)),
    ]
    print(f"NLE inference, {len(texts)} test instructions (mean {words:.1f} words), torch {torch.__version__}, "
          f"{args.threads} thread(s), {platform.processor() or platform.machine()}")
    print("wall = elapsed time; cpu = this process's CPU time (close to wall on an idle machine)")
    print(f"{'decoder':<14} {'batch':>6} {'wall ms/instr':>14} {'cpu ms/instr':>13}")
    for name, b, (ms, cpu) in rows:
        print(f"{name:<14} {b:>6} {ms:>14.3f} {cpu:>13.3f}")


if __name__ == "__main__":
    main()
