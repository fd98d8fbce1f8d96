"""The encoder's errors on a diagnostic draw: generated instructions drawn like the training data (training
templates and constructions, as :func:`~kitti_lang.language.corpus.fresh_training_examples` draws them) from a
stream that training never reads, and never equal to a text of an evaluated split. Such a draw is validation
data: its errors may guide the reading, as those of ``val`` do; the test splits are never read.

    python benchmarks/nle_diagnose.py [--n 20000] [--round 99995] [--medium 0.3] [--show 40] [--json FILE]

Training reads rounds 1 .. epochs - 1 and ``val_long_plans`` is round 99991
(:data:`~kitti_lang.language.evaluate.VAL_LONG_ROUND`); session 9 looked at rounds 99993-99995. Printed: the
number of errors, then up to ``--show`` of them as ``instruction | gold | encoder (from) | rule parser``.
"""

from __future__ import annotations

import argparse
import json
import time


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=20000, help="instructions to draw (default 20000)")
    ap.add_argument("--round", type=int, default=99995, help="the draw's stream (default 99995; not 1 .. epochs - 1)")
    ap.add_argument("--medium", type=float, default=0.3, help="share of plans with 3-5 decisions (default 0.3)")
    ap.add_argument("--long", type=float, default=0.0, help="share of plans with 10-15 tokens (default 0)")
    ap.add_argument("--show", type=int, default=40, help="errors to print (default 40)")
    ap.add_argument("--json", help="write every error to this JSON file")
    ap.add_argument("--checkpoint", help="NLE checkpoint directory (default: the shipped one)")
    args = ap.parse_args(argv)

    from kitti_lang.language.corpus import fresh_training_examples, generate
    from kitti_lang.language.encode import NaturalLanguageEncoder
    from kitti_lang.language.settings import NLETrainConfig

    enc = NaturalLanguageEncoder.load(args.checkpoint, compiled=True)
    cfg = NLETrainConfig(**enc.meta["config"])
    if 1 <= args.round < cfg.epochs:
        ap.error(f"round {args.round} is a training round of this checkpoint (1 .. {cfg.epochs - 1})")
    t0 = time.perf_counter()
    draw = fresh_training_examples(generate(cfg.corpus), args.n, args.round, args.medium, args.long)
    res = enc.encode_many([e.text for e in draw])
    errors = [{"instruction": e.text, "gold": " ".join(e.tokens), "encoder": " ".join(r.encoding or ()) or f"({r.error})",
               "from": r.source, "rules": " ".join(r.rules_encoding or ())}
              for e, r in zip(draw, res) if tuple(r.encoding or ()) != e.tokens]
    print(f"{len(draw)} instructions (round {args.round}), {len(errors)} errors "
          f"({100 * (1 - len(errors) / max(len(draw), 1)):.2f} % exact), {time.perf_counter() - t0:.0f} s")
    for err in errors[: args.show]:
        print(f"{err['instruction']} | {err['gold']} | {err['encoder']} ({err['from']}) | {err['rules']}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(errors, f, indent=1)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
