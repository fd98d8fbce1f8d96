"""Evaluation of the NLE: exact match and token accuracy per split, for the model and the rule parser,
and how often the two disagree.

Metrics: *exact match* = the whole predicted encoding equals the gold one; *token accuracy* = matching
positions / max(len(gold), len(predicted)), summed over the split. An instruction the encoder refuses
(no behaviour found, too long) counts as an empty prediction. *Disagreement* = the share of
instructions where the model's encoding differs from the rule parser's (see
:attr:`~kitti_lang.language.encode.EncodeResult.disagrees`).

Splits: the generated test split (templates and constructions seen in training), held-out templates,
held-out constructions, long plans (10-15 tokens), generated no-behaviour instructions, and the two
hand-written sets (:mod:`kitti_lang.language.people`, written with the generator, and
:mod:`kitti_lang.language.handwritten`, written independently of it), each with its no-behaviour list.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from pathlib import Path

from kitti_lang.errors import ModelError
from kitti_lang.language.corpus import Corpus, Example, generate


def score(gold: Sequence[Sequence[str]], pred: Sequence[Sequence[str] | None]) -> dict[str, float]:
    """Exact match and token accuracy (see module docstring); ``None`` predictions count as empty."""
    em = 0
    hit = 0
    tot = 0
    for g, p in zip(gold, pred):
        p = tuple(p or ())
        g = tuple(g)
        em += p == g
        hit += sum(a == b for a, b in zip(g, p))
        tot += max(len(g), len(p), 1)
    n = max(len(gold), 1)
    return {"exact_match": em / n, "token_accuracy": hit / max(tot, 1), "n": len(gold)}


def evaluate_model(model, vocab, examples: Sequence[Example], beam: int = 1) -> dict:
    """The bare model (no refusal checks) on generated examples: used for validation while training."""
    from kitti_lang.language.decode import decode_texts

    dec = decode_texts(model, vocab, [e.text for e in examples], beam)
    return score([e.tokens for e in examples], [d[0] for d in dec])


#: the thresholds of the encoder's rule fallback (:data:`~kitti_lang.language.encode.RULES_FALLBACK_BELOW`)
#: that :func:`fallback_sweep` tries on the validation splits (0: the model alone)
FALLBACK_GRID = (0.0, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95, 0.97, 0.98, 0.99, 0.995, 0.999, 1.0)
#: the hand-written validation sets: split name (= module of :mod:`kitti_lang.language`) -> the name of its list of
#: (instruction, gold) pairs; the module also holds ``<name>_NO_BEHAVIOUR`` (texts that must be refused) and
#: ``IN_TRAINING_SPLIT`` (its texts that the generated training split also holds)
HANDWRITTEN_VALIDATION: dict[str, str] = {
    "handwritten_val": "HANDWRITTEN_VAL", "handwritten_v4": "HANDWRITTEN_V4", "handwritten_v5": "HANDWRITTEN_V5",
    "handwritten_v6": "HANDWRITTEN_V6", "handwritten_v7": "HANDWRITTEN_V7", "handwritten_v8": "HANDWRITTEN_V8",
    "handwritten_v9": "HANDWRITTEN_V9", "handwritten_v10": "HANDWRITTEN_V10", "handwritten_v11": "HANDWRITTEN_V11",
    "handwritten_v12": "HANDWRITTEN_V12", "handwritten_v13": "HANDWRITTEN_V13", "handwritten_v14":
    "HANDWRITTEN_V14", "handwritten_v15": "HANDWRITTEN_V15", "handwritten_v16": "HANDWRITTEN_V16",
    "handwritten_v17": "HANDWRITTEN_V17", "handwritten_v18": "HANDWRITTEN_V18", "handwritten_v19":
    "HANDWRITTEN_V19", "handwritten_v20": "HANDWRITTEN_V20", "handwritten_v21": "HANDWRITTEN_V21",
    "handwritten_v22": "HANDWRITTEN_V22", "handwritten_v23": "HANDWRITTEN_V23", "handwritten_v24":
    "HANDWRITTEN_V24", "handwritten_v25": "HANDWRITTEN_V25", "handwritten_v26": "HANDWRITTEN_V26",
    "handwritten_v27": "HANDWRITTEN_V27", "handwritten_v28": "HANDWRITTEN_V28"}
#: the splits the fallback threshold is chosen on (validation only): name -> the evaluation sets it pools (each
#: hand-written validation set with its no-behaviour list)
FALLBACK_SPLITS = {"val": ("val",), "val_long_plans": ("val_long_plans",)} | {
    name: (name, f"{name}_no_behaviour") for name in HANDWRITTEN_VALIDATION}


def handwritten_validation(name: str) -> tuple[list[tuple[str, str]], list[str], frozenset[str]]:
    """The hand-written validation set ``name`` (:data:`HANDWRITTEN_VALIDATION`): its (instruction, gold) pairs, its
    no-behaviour texts and its ``IN_TRAINING_SPLIT``."""
    import importlib

    module = importlib.import_module(f"kitti_lang.language.{name}")
    const = HANDWRITTEN_VALIDATION[name]
    return getattr(module, const), getattr(module, f"{const}_NO_BEHAVIOUR"), module.IN_TRAINING_SPLIT


def fallback_sweep(encoder, sets: dict[str, list[tuple[str, tuple[str, ...]]]],
                   grid: Sequence[float] = FALLBACK_GRID) -> list[dict]:
    """Exact matches of ``encoder`` on the validation splits (:data:`FALLBACK_SPLITS`) at each fallback threshold
    of ``grid``: one row per threshold with the count per split and their mean exact match (``score``);
    ``encoder.fallback_below`` is restored afterwards."""
    keep = encoder.fallback_below
    rows = []
    try:
        for tau in grid:
            encoder.fallback_below = tau
            row: dict = {"fallback_below": tau, "correct": {}, "n": {}}
            for name, parts in FALLBACK_SPLITS.items():
                pairs = [p for part in parts for p in sets[part]]
                res = encoder.encode_many([t for t, _ in pairs])
                row["correct"][name] = sum(tuple(r.encoding or ()) == tuple(g) for r, (_, g) in zip(res, pairs))
                row["n"][name] = len(pairs)
            row["score"] = sum(row["correct"][k] / max(row["n"][k], 1) for k in row["n"]) / len(row["n"])
            rows.append(row)
    finally:
        encoder.fallback_below = keep
    return rows


def choose_fallback(rows: list[dict]) -> float:
    """The threshold with the highest mean exact match over the validation splits (each split weighs the same:
    the hand-written one is ten times smaller than the generated ones, and unlike them written apart from the
    generator); of a tie the smallest (the one that departs least from the model)."""
    best = max(round(r["score"], 12) for r in rows)
    return min(r["fallback_below"] for r in rows if round(r["score"], 12) == best)


#: the stream of :func:`~kitti_lang.language.corpus.fresh_training_examples` that gives the validation
#: long plans (training uses rounds 1 .. epochs - 1; this one is never trained on)
VAL_LONG_ROUND = 99991


def evaluation_sets(corpus: Corpus) -> dict[str, list[tuple[str, tuple[str, ...]]]]:
    """Split name -> (instruction, gold tokens); the no-behaviour splits have empty gold. The first ones are
    validation sets (what the encoder's settings are chosen on): the generated validation split, 1000 long plans
    drawn like the training data (training templates, 10-15 tokens), and the hand-written validation sets
    (:data:`HANDWRITTEN_VALIDATION`: v3-val and v4-v14) with their no-behaviour lists."""
    from kitti_lang.language.corpus import fresh_training_examples
    from kitti_lang.language.handwritten import HANDWRITTEN_V2, HANDWRITTEN_V2_NO_BEHAVIOUR
    from kitti_lang.language.people import NO_BEHAVIOUR, PAPER_EXAMPLES, PEOPLE_DEV

    val_long = fresh_training_examples(corpus, 1000, VAL_LONG_ROUND, 0.0, 1.0)
    sets: dict[str, list[tuple[str, tuple[str, ...]]]] = {
        "val": [(e.text, e.tokens) for e in corpus["val"]],
        "val_long_plans": [(e.text, e.tokens) for e in val_long]}
    for name in HANDWRITTEN_VALIDATION:
        pairs, refused, _ = handwritten_validation(name)
        sets[name] = [(t, tuple(g.split())) for t, g in pairs]
        sets[f"{name}_no_behaviour"] = [(t, ()) for t in refused]
    return sets | {
        "paper_examples": [(t, tuple(g.split())) for t, g in PAPER_EXAMPLES],
        "test": [(e.text, e.tokens) for e in corpus["test"]],
        "heldout_templates": [(e.text, e.tokens) for e in corpus["heldout"]],
        "heldout_constructions": [(e.text, e.tokens) for e in corpus["heldout_constructions"]],
        "long_plans": [(e.text, e.tokens) for e in corpus["long"]],
        "no_behaviour": [(e.text, ()) for e in corpus["null_eval"]],
        "handwritten": [(t, tuple(g.split())) for t, g in PEOPLE_DEV],
        "handwritten_no_behaviour": [(t, ()) for t in NO_BEHAVIOUR],
        "handwritten_v2": [(t, tuple(g.split())) for t, g in HANDWRITTEN_V2],
        "handwritten_v2_no_behaviour": [(t, ()) for t in HANDWRITTEN_V2_NO_BEHAVIOUR],
    }


def evaluate_all(checkpoint: str | Path, beam: int = 1, threads: int = 1) -> dict:
    """The encoder as shipped (``model``: :class:`~kitti_lang.language.encode.NaturalLanguageEncoder`, i.e.
    with the refusal checks, clause by clause, and the rule parser's reading where the model is unsure and
    the two differ, or where the model's whole-instruction reading agrees with it), the model alone
    (``model_alone``: the same without either), the model reading
    each instruction whole (``model_whole``, the encoder before clauses, without the fallback) and the rule
    parser on every split of :func:`evaluation_sets`. The corpus is regenerated from the checkpoint's
    recorded config (same seed -> same splits)."""
    import torch

    from kitti_lang.language.encode import NaturalLanguageEncoder
    from kitti_lang.language.settings import NLETrainConfig
    from kitti_lang.provenance import git_commit, portable_path

    torch.set_num_threads(threads)
    model_enc = NaturalLanguageEncoder.load(checkpoint, beam=beam, threads=threads)
    alone_enc = NaturalLanguageEncoder.load(checkpoint, beam=beam, threads=threads, fallback_below=0.0, vote_whole=False)
    whole_enc = NaturalLanguageEncoder.load(checkpoint, beam=beam, threads=threads, clauses=False, fallback_below=0.0,
                                            vote_whole=False)
    rules_enc = NaturalLanguageEncoder.load(engine="rules")
    if "config" not in model_enc.meta:
        raise ModelError(f"{checkpoint}: config.json with the training config is missing; cannot regenerate the corpus")
    cfg = NLETrainConfig(**model_enc.meta["config"])
    out: dict = {"checkpoint": portable_path(checkpoint), "beam": beam, "threads": threads, "clauses": model_enc.clauses,
                 "fallback_below": model_enc.fallback_below, "vote_whole": model_enc.vote_whole, "splits": {},
                 "corpus_seed": cfg.corpus.seed, "git_commit": git_commit()}
    timing = 0.0
    corpus = generate(cfg.corpus)
    check_corpus(corpus, model_enc.meta, checkpoint)
    sets = evaluation_sets(corpus)
    out["fallback_sweep"] = fallback_sweep(model_enc, sets)
    out["fallback_chosen"] = choose_fallback(out["fallback_sweep"])
    for name, pairs in sets.items():
        texts = [t for t, _ in pairs]
        gold = [g for _, g in pairs]
        t0 = time.perf_counter()
        pm = model_enc.encode_many(texts)
        dt = time.perf_counter() - t0
        if name == "test":
            timing = 1000 * dt / max(len(texts), 1)
        pr = rules_enc.encode_many(texts)
        pw = whole_enc.encode_many(texts)
        pa = alone_enc.encode_many(texts)
        out["splits"][name] = {"model": score(gold, [r.encoding for r in pm]),
                               "model_alone": score(gold, [r.encoding for r in pa]),
                               "model_whole": score(gold, [r.encoding for r in pw]),
                               "rules": score(gold, [r.encoding for r in pr]),
                               "disagreement": sum(r.disagrees for r in pm) / max(len(pm), 1),
                               "answered_by_rules": sum(r.source == "rules" for r in pm) / max(len(pm), 1),
                               "errors": [{"instruction": t, "gold": " ".join(g), "model": r.as_json().get(
                                   "encoding", r.error), "from": r.source, "rules": " ".join(q.encoding or ())}
                                          for t, g, r, q in zip(texts, gold, pm, pr)
                                          if tuple(r.encoding or ()) != g][:40]}
    out["ms_per_instruction"] = timing
    held = corpus["heldout_constructions"]
    out["heldout_by_construction"] = by_construction(held, model_enc.encode_many([e.text for e in held]))
    return out


def check_corpus(corpus: Corpus, meta: dict, checkpoint) -> None:
    """Raise :class:`~kitti_lang.errors.ModelError` where the corpus regenerated from a checkpoint's config is not the
    one it was trained on (``corpus_fingerprint`` in its config.json): its val and test splits could then hold
    training texts. A checkpoint without a fingerprint is not checked."""
    want = meta.get("corpus_fingerprint")
    if want is not None and corpus.fingerprint() != want:
        raise ModelError(f"{checkpoint}: the corpus regenerated from its config is not the one it was trained on "
                         "(corpus_fingerprint differs): the generator's output has changed since (keep "
                         "language/corpus_text.py as it was, or retrain with `kitti-lang train nle`)")


def by_construction(examples: Sequence[Example], results) -> dict[str, dict[str, float]]:
    """Exact match of the held-out constructions split, per held-out construction (the one each instruction
    was generated with; :data:`~kitti_lang.language.constructions.HELDOUT_CONSTRUCTIONS`)."""
    from kitti_lang.language.constructions import HELDOUT_CONSTRUCTIONS

    tally: dict[str, list[int]] = {c: [0, 0] for c in sorted(HELDOUT_CONSTRUCTIONS)}
    for e, r in zip(examples, results):
        names = {t.split("#", 1)[0].removeprefix("cx/") for t in e.templates if t.startswith("cx/")}
        for c in names & HELDOUT_CONSTRUCTIONS:
            tally[c][0] += 1
            tally[c][1] += tuple(r.encoding or ()) == e.tokens
    return {c: {"n": n, "exact_match": ok / n if n else 0.0} for c, (n, ok) in tally.items()}
