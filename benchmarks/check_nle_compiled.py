"""The compiled greedy NLE decoder (language/compiled.py) against the numpy one (the reference), on every
instruction the NLE evaluation reads and every annotated route's instruction.

    python benchmarks/check_nle_compiled.py [--checkpoint DIR]

The instructions: :func:`~kitti_lang.language.evaluate.evaluation_sets` of the corpus regenerated from
the checkpoint's config (as ``kitti-lang nle-eval`` reads them) and the ``instruction`` of every route
in annotations/*.yaml. Each is encoded alone (``encode_many([text])``, as the replay calls the NLE) by
both decoders; printed: how many results differ (encoding, refusal, rule encoding), the largest
difference of the confidences, how many differ when each split is encoded in one call (as
``kitti-lang nle-eval`` does: the clauses batched in torch, the repairs through GreedyOne), and,
decoding each instruction's clauses directly (GreedyOne), how many clause decodes differ in tokens and
the largest differences of their probabilities.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def instructions(cfg) -> dict[str, list[str]]:
    import yaml

    from kitti_lang.language.corpus import generate
    from kitti_lang.language.evaluate import evaluation_sets

    out = {name: [t for t, _ in pairs] for name, pairs in evaluation_sets(generate(cfg.corpus)).items()}
    out["annotations"] = [r["instruction"] for path in sorted((REPO / "annotations").glob("*.yaml"))
                          for r in (yaml.safe_load(path.read_text()).get("routes") or [])]
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--checkpoint", default=None)
    args = ap.parse_args()

    from kitti_lang.language.clauses import clause_sources
    from kitti_lang.language.encode import NaturalLanguageEncoder
    from kitti_lang.language.settings import NLETrainConfig

    ref = NaturalLanguageEncoder.load(args.checkpoint, compiled=False)
    new = NaturalLanguageEncoder(ref.model, ref.vocab, ref.meta, compiled=True)
    sets = instructions(NLETrainConfig(**ref.meta["config"]))
    t0 = time.perf_counter()
    total = differ = batch_differ = clause_total = clause_differ = 0
    d_conf = d_prob = d_min = 0.0
    shown = []
    for name, texts in sets.items():
        n_diff = 0
        for text in texts:
            [a], [b] = ref.encode_many([text]), new.encode_many([text])
            if (a.encoding, a.error, a.rules_encoding) != (b.encoding, b.error, b.rules_encoding):
                n_diff += 1
                shown.append((name, text, a.encoding or a.error, b.encoding or b.error))
            if a.confidence is not None and b.confidence is not None:
                d_conf = max(d_conf, abs(a.confidence - b.confidence))
            elif (a.confidence is None) != (b.confidence is None):
                n_diff += 1
            sources = [ref.vocab.ids(c) for c in clause_sources(ref.vocab.words(text))]
            for x, y in zip(ref._one.decode_many(sources), new._one.decode_many(sources)):
                clause_total += 1
                clause_differ += x.ids != y.ids
                d_prob = max(d_prob, abs(x.prob - y.prob))
                d_min = max(d_min, abs(x.min_token_prob - y.min_token_prob))
        # the whole split in one call, as nle-eval reads it: clauses batched in torch, the repairs (a few
        # sources each) through GreedyOne
        n_batch = sum((a.encoding, a.error) != (b.encoding, b.error)
                      for a, b in zip(ref.encode_many(texts), new.encode_many(texts)))
        total += len(texts)
        differ += n_diff
        batch_differ += n_batch
        print(f"{name:<28} {len(texts):>6} instructions, {n_diff} differ one at a time, {n_batch} in one call")
    assert new._one.compiled and not ref._one.compiled
    print(f"all: {total} instructions, {differ} differ one at a time (encoding, refusal or rule encoding; "
          f"max |confidence difference| {d_conf:.2e}), {batch_differ} in one call per split")
    print(f"clauses decoded directly: {clause_total}, {clause_differ} differ in tokens; max |prob difference| "
          f"{d_prob:.2e}, max |min token prob difference| {d_min:.2e}  ({time.perf_counter() - t0:.0f} s)")
    for name, text, a, b in shown[:20]:
        print(f"  {name}: {text!r}: numpy {a}, compiled {b}")


if __name__ == "__main__":
    main()
