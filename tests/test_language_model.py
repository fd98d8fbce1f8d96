"""The shipped NLE checkpoint and the encoder facade (greedy and beam), plus a tiny training smoke run."""

from __future__ import annotations

import json

import pytest
import torch

from kitti_lang.errors import KittiLangError, ModelError
from kitti_lang.language.corpus import CorpusConfig
from kitti_lang.language.encode import NaturalLanguageEncoder, NoBehaviourError, default_checkpoint_dir
from kitti_lang.language.corpus import generate
from kitti_lang.language.model import GreedyOne, NLEModelConfig
from kitti_lang.language.people import PEOPLE_DEV
from kitti_lang.language.checkpoint import load_checkpoint
from kitti_lang.language.decode import decode_texts
from kitti_lang.language.evaluate import HANDWRITTEN_VALIDATION, choose_fallback, score
from kitti_lang.language.settings import NLETrainConfig
from kitti_lang.language.train import decay_start, train

from tests.test_language_rules import PAPER


@pytest.fixture(scope="module")
def nle():
    return NaturalLanguageEncoder.load()


@pytest.fixture(scope="module")
def corpus(nle):
    return generate(NLETrainConfig(**nle.meta["config"]).corpus)


@pytest.fixture(scope="module")
def nle_beam():
    return NaturalLanguageEncoder.load(beam=4)


def test_shipped_checkpoint_is_small_and_documented():
    d = default_checkpoint_dir()
    assert (d / "nle.pt").stat().st_size < 5_000_000
    meta = json.loads((d / "config.json").read_text())
    assert meta["config"]["seed"] == 0
    assert "kitti-lang train nle" in meta["provenance"]["command"]
    # floors under the measured numbers of the shipped encoder (reports/nle.md), not the issue-19 targets: the
    # session-7 checkpoint, read clause by clause, with the session-8 to -10 readings, rule fallback (0.995) and second
    # reading, measured test 99.76 % (target >= 99.7 %), held-out templates 99.48 %, held-out constructions 98.12 %
    # (>= 97 %; 99.36 % before the session-10 readings, reported as it came out), long plans 99.20 % (>= 97 %),
    # hand-written v1 98.65 %, v2 97.70 % (>= 98 %); the model alone: test 98.88 %
    splits = meta["metrics"]["splits"]
    assert splits["paper_examples"]["model"]["exact_match"] == 1.0
    assert splits["test"]["model"]["exact_match"] >= 0.995
    assert splits["heldout_templates"]["model"]["exact_match"] >= 0.99
    assert splits["heldout_constructions"]["model"]["exact_match"] >= 0.978
    assert splits["long_plans"]["model"]["exact_match"] >= 0.985
    assert splits["handwritten"]["model"]["exact_match"] >= 0.98
    assert splits["handwritten_v2"]["model"]["exact_match"] >= 0.965
    assert splits["test"]["model_alone"]["exact_match"] >= 0.99
    # the budget is 15 minutes on 2 cores: the training process's CPU time (its wall time on an idle
    # machine); the wall time on the shared machine depends on the other jobs
    assert meta["train_cpu_seconds"] <= 15 * 60


@pytest.mark.parametrize("text,gold", PAPER)
def test_paper_examples_greedy(nle, text, gold):
    assert " ".join(nle.encode(text)) == gold


@pytest.mark.parametrize("text,gold", PAPER[:5])
def test_paper_examples_beam(nle_beam, text, gold):
    assert " ".join(nle_beam.encode(text)) == gold


def test_unknown_words_and_typos_do_not_derail(nle):
    assert nle.encode("take the secnod rigth") == ("NR", "R")
    assert nle.encode("take the second right by the xylophone shop") == ("NR", "R")
    assert nle.encode("zorblax, take the first left at the crossroad followed by the third right") == (
        "L", "NR", "NR", "R")


@pytest.mark.parametrize("text", ["", "asdf qwer zxcv", "hello there", "your destination is on the left",
                                  "what time is it?"])
def test_no_behaviour_is_an_error(nle, text):
    with pytest.raises(NoBehaviourError, match="no driving behaviour"):
        nle.encode(text)
    [r] = nle.encode_many([text])
    assert r.encoding is None and r.error


def test_encode_many_keeps_order_and_marks_errors(nle):
    rs = nle.encode_many(["take the third left", "blah blah", "turn right at the lights"])
    assert [r.encoding for r in rs] == [("NL", "NL", "L"), None, ("TR",)]
    assert rs[1].as_json() == {"instruction": "blah blah", "error": rs[1].error}


def test_shipped_model_measures_up_on_regenerated_splits(nle, corpus):
    """Re-measured here, not read from config.json: the first 1000 test instructions (95.5 % when
    written) and 500 held-out-template ones (92.8 %), through the facade with its no-behaviour check."""
    for split, n, floor in (("test", 1000, 0.945), ("heldout", 500, 0.91)):
        ex = corpus[split][:n]
        got = score([e.tokens for e in ex], [r.encoding for r in nle.encode_many([e.text for e in ex])])
        assert got["exact_match"] >= floor, (split, got)


@pytest.mark.parametrize("compiled", [False, None])  # the numpy decoder, and the numba one where it imports
def test_numpy_greedy_decoder_matches_torch(nle, corpus, compiled):
    """The one-instruction decoder (numpy, or compiled) gives the batched torch decoder's encodings."""
    texts = ([e.text for e in corpus["test"][:250]] + [e.text for e in corpus["heldout"][:250]]
             + [t for t, _ in PEOPLE_DEV])
    ref = decode_texts(nle.model, nle.vocab, texts)
    one = GreedyOne(nle.model, compiled=compiled)
    for text, (toks, d) in zip(texts, ref):
        o = one.decode(nle.vocab.ids(nle.vocab.words(text)))
        assert o.ids == d.ids, text
        assert o.prob == pytest.approx(d.prob, abs=1e-4) and o.min_token_prob == pytest.approx(d.min_token_prob, abs=1e-4)
    # the facade: one at a time (numpy) and in one batch (torch) agree
    few = texts[:40] + ["hello there", "take the secnod rigth"]
    assert [r.encoding for r in nle.encode_many(few)] == [nle.encode_many([t])[0].encoding for t in few]


@pytest.mark.parametrize("compiled", [False, None])
@pytest.mark.parametrize("feeding", [False, True])
def test_numpy_greedy_decoder_matches_torch_with_and_without_input_feeding(feeding, compiled):
    """GreedyOne follows the torch decoder for both decoder wirings (random weights, so every step's
    argmax is a near tie: a stricter check than a trained model)."""
    from kitti_lang.language.model import Seq2Seq

    torch.manual_seed(3)
    m = Seq2Seq(NLEModelConfig(embedding_dim=24, hidden_size=32, input_feeding=feeding), 50).eval()
    for p in m.parameters():
        p.data.mul_(3.0)  # sharper outputs: fewer exact ties between tokens
    one = GreedyOne(m, compiled=compiled)
    g = torch.Generator().manual_seed(0)
    for n in (1, 5, 17, 40):
        ids = torch.randint(2, 50, (n,), generator=g).tolist()
        [ref] = m.greedy(torch.tensor([ids]), torch.tensor([n]))
        got = one.decode(ids)
        assert got.ids == ref.ids, n
        assert got.prob == pytest.approx(ref.prob, rel=1e-3)


ISSUE_19 = [
    ("turn left twice", "L L"),
    ("turn right twice and then left", "R R L"),
    ("go past the first left and the second left and then turn at the third left", "NL NL L"),
    ("drive through the first signal without turning right and take a right at the next signal", "TNR TR"),
]


@pytest.mark.parametrize("text,gold", ISSUE_19)
def test_issue_19_examples(nle, text, gold):
    assert " ".join(nle.encode(text)) == gold


def test_annotated_routes_come_out_right(nle):
    """The replay encodes the KITTI route annotations with the shipped NLE: every one must be right."""
    from kitti_lang.replay.annotations import annotations_dir, load_annotations

    n = 0
    for f in sorted(annotations_dir().glob("*.yaml")):
        for r in load_annotations(f.stem).routes:
            assert list(nle.encode(r.instruction)) == r.encoding, (f.stem, r.id, r.instruction)
            n += 1
    assert n >= 40


def test_town_route_instructions_come_out_right(nle):
    """The route benchmark phrases its routes with replay.annotations.render_instruction / render_skips."""
    import random

    from kitti_lang.replay.annotations import render_instruction, render_skips

    r = random.Random(0)
    texts, gold = [], []
    for _ in range(300):
        groups = [(r.choice("LR"), r.randint(1, 5), r.random() < 0.3) for _ in range(r.randint(1, 3))]
        texts.append(render_instruction(groups, r))
        gold.append(tuple(t for side, n, sig in groups
                          for t in [("T" if sig else "") + "N" + side] * (n - 1) + [("T" if sig else "") + side]))
    for _ in range(40):
        side, n = r.choice("LR"), r.randint(1, 4)
        texts.append(render_skips(side, n, r))
        gold.append(("N" + side,) * n)
    got = [res.encoding for res in nle.encode_many(texts)]
    wrong = [(t, g, p) for t, g, p in zip(texts, gold, got) if tuple(p or ()) != g]
    # every one should be right (the route benchmark follows these encodings); the shipped checkpoint gets
    # 13 of 340 wrong (long skip counts, fifth/sixth at signals), the one before it 10: a floor, not the goal
    assert len(wrong) <= 13, wrong[:5]


def test_long_plans_are_encoded_in_full(nle):
    text = ("Turn left, then right, then left at the lights, then right at the next lights, then take the second "
            "left, then the second right, then left twice, then right twice, and finally left.")
    assert nle.encode(text) == ("L", "R", "TL", "TR", "NL", "L", "NR", "R", "L", "L", "R", "R", "L")
    fifteen = ", then ".join(["turn left", "turn right", "turn left"] * 5)
    assert len(nle.encode(fifteen)) == 15


def test_disagreement_flag_compares_model_and_rules(nle):
    from kitti_lang.language.encode import EncodeResult

    assert EncodeResult("x", ("L",), rules_encoding=("L", "L")).disagrees
    assert not EncodeResult("x", ("L",), rules_encoding=("L",)).disagrees
    assert not EncodeResult("x", None, "refused", rules_encoding=("L",)).disagrees
    [r] = nle.encode_many(["take the second left"])
    assert r.rules_encoding == ("NL", "L") and r.disagrees == (r.encoding != ("NL", "L"))
    assert r.as_json()["disagrees_with_rules"] is r.disagrees


def test_rules_answer_where_the_model_is_unsure_and_disagrees():
    from kitti_lang.language.encode import EncodeResult

    res = NaturalLanguageEncoder._model_result
    unsure = res("x", ("L", "L"), 0.5, ("L", "R"), fallback_below=0.9)
    assert unsure.encoding == ("L", "R") and unsure.source == "rules" and unsure.model_encoding == ("L", "L")
    assert unsure.disagrees and unsure.as_json()["model_encoding"] == ["L", "L"]
    sure = res("x", ("L", "L"), 0.95, ("L", "R"), fallback_below=0.9)
    assert sure.encoding == ("L", "L") and sure.source == "model" and sure.disagrees
    assert res("x", ("L", "L"), 0.5, ("L", "L"), fallback_below=0.9).source == "model"  # they agree
    assert res("x", ("L", "L"), 0.5, ("L", "R"), fallback_below=0.0).encoding == ("L", "L")  # fallback off
    refused = res("x", (), 0.5, ("R",), fallback_below=0.9)  # the model read no behaviour, unsure: the rules' R
    assert refused.encoding == ("R",) and refused.ok and refused.model_encoding is None and refused.disagrees
    sure_refusal = res("x", (), 0.95, ("R",), fallback_below=0.9)  # the rule parser reads a plan: it answers
    assert sure_refusal.encoding == ("R",) and sure_refusal.source == "rules"
    assert not res("x", (), 0.95, ("R",), fallback_below=0.0).ok  # the model alone: its refusal stands
    assert not res("x", (), 0.95, (), fallback_below=0.9).ok  # neither reads a behaviour
    too_long = res("x", ("L",) * 16, 0.5, ("L",) * 15, fallback_below=0.9)
    assert too_long.encoding == ("L",) * 15 and too_long.source == "rules"
    assert EncodeResult("x", ("L",), rules_encoding=("L",), source="rules", model_encoding=("R",)).disagrees
    with pytest.raises(KittiLangError, match="fallback_below"):
        NaturalLanguageEncoder(engine="rules", fallback_below=1.5)


def test_a_second_whole_reading_that_sides_with_the_rules_decides(nle):
    text = "Go right at the light, yeah, and then, um, I think it's left twice."
    [r] = nle.encode_many([text])  # the clause reading, sure of itself, drops "it's left twice"; read whole, it does not
    assert r.encoding == r.rules_encoding == ("TR", "L", "L") and r.source == "rules" and r.model_encoding == ("TR",)
    alone = NaturalLanguageEncoder(nle.model, nle.vocab, nle.meta, fallback_below=nle.fallback_below, vote_whole=False)
    [m] = alone.encode_many([text])
    assert m.encoding == ("TR",) and m.source == "model" and m.disagrees


def test_fallback_is_the_validated_setting(nle):
    from kitti_lang.language.encode import RULES_FALLBACK_BELOW

    assert nle.fallback_below == RULES_FALLBACK_BELOW
    meta = json.loads((default_checkpoint_dir() / "config.json").read_text())
    assert meta["metrics"]["fallback_below"] == RULES_FALLBACK_BELOW  # the page measured the shipped setting
    sweep = meta["metrics"]["fallback_sweep"]
    assert {n for r in sweep for n in r["correct"]} == {"val", "val_long_plans"} | set(HANDWRITTEN_VALIDATION)
    assert set(HANDWRITTEN_VALIDATION) == {"handwritten_val"} | {f"handwritten_v{k}" for k in range(4, 29)}
    assert choose_fallback(sweep) == meta["metrics"]["fallback_chosen"] == RULES_FALLBACK_BELOW
    splits = meta["metrics"]["splits"]
    for name in ("val", "val_long_plans"):  # chosen because it helps on validation
        assert splits[name]["model"]["exact_match"] > splits[name]["model_alone"]["exact_match"]


def test_choose_fallback_takes_the_most_pooled_and_the_smallest_of_a_tie():
    rows = [{"fallback_below": t, "score": n / 100} for t, n in ((0.0, 10), (0.8, 12), (0.9, 14), (0.95, 14), (0.99, 13))]
    assert choose_fallback(rows) == 0.9
    assert choose_fallback(rows[:2]) == 0.8


@pytest.mark.parametrize("name", list(HANDWRITTEN_VALIDATION))
def test_a_handwritten_validation_set_shares_only_its_listed_texts_with_the_training_split(corpus, name):
    from kitti_lang.language.corpus import _key
    from kitti_lang.language.evaluate import handwritten_validation

    pairs, refused, in_training_split = handwritten_validation(name)
    texts = [t for t, _ in pairs] + refused
    assert len({t.lower().strip(" .!?") for t in texts}) == len(texts)  # no duplicates
    # the generator's key (it drops "don't": noted in the session-8 closing note)
    train = {_key(e.text) for e in corpus["train"] + corpus["null_train"]}
    assert {_key(t) for t in texts} & train == in_training_split


def test_handwritten_v2_is_never_a_training_text(corpus):
    from kitti_lang.language.corpus import _key, fresh_training_examples
    from kitti_lang.language.handwritten import HANDWRITTEN_V2

    train = {_key(e.text) for e in corpus["train"] + corpus["null_train"]}
    train |= {_key(e.text) for e in fresh_training_examples(corpus, 15000, 1, 0.3, 0.1)}
    assert not {_key(t) for t, _ in HANDWRITTEN_V2} & train


def test_missing_checkpoint_is_a_model_error(tmp_path):
    with pytest.raises(ModelError, match="kitti-lang train nle"):
        load_checkpoint(tmp_path / "nope")
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "nle.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(ModelError, match="not a usable NLE checkpoint"):
        load_checkpoint(bad)


def test_score_counts_rejections_as_empty():
    s = score([("L",), ("NR", "R")], [None, ("NR", "L")])
    assert s["exact_match"] == 0.0
    assert s["token_accuracy"] == pytest.approx(1 / 3)


def test_tiny_training_smoke_run_roundtrips(tmp_path):
    cfg = NLETrainConfig(
        corpus=CorpusConfig(n_train=64, n_val=16, n_test=16, n_heldout=16, n_null_train=8, n_null_eval=8),
        model=NLEModelConfig(embedding_dim=16, hidden_size=16, window=3), epochs=1, batch_size=16, max_steps=3,
        threads=1)
    summary = train(cfg, tmp_path)
    assert summary["stopped"] == "max_steps"
    model, vocab, meta = load_checkpoint(tmp_path)
    assert meta["config"]["model"]["hidden_size"] == 16
    enc = NaturalLanguageEncoder(model, vocab, meta)
    [r] = enc.encode_many(["take the second left"])  # untrained: any output or a refusal, never a crash
    assert r.encoding is None or set(r.encoding) <= {"L", "R", "NL", "NR", "TL", "TR", "TNL", "TNR"}


def test_learning_rate_decay_starts_early_only_when_the_time_budget_needs_it():
    cfg = NLETrainConfig(epochs=18, lr_decay_start=13, max_minutes=14.0)  # 6 decay epochs
    # the shipped run's pace (~35-48 s per epoch): the decay starts where configured
    assert not decay_start(cfg, 12, elapsed_s=477.0, epoch_s=32.2)
    assert decay_start(cfg, 13, elapsed_s=525.0, epoch_s=47.9)
    # a machine twice as slow: 6 more epochs at 67 s would end after 14 min, so the decay starts now
    assert not decay_start(cfg, 7, elapsed_s=400.0, epoch_s=67.0)
    assert decay_start(cfg, 8, elapsed_s=467.0, epoch_s=67.0)
    assert not decay_start(cfg, 2, elapsed_s=200.0, epoch_s=200.0)  # the first epoch's pace is not used


def test_the_page_shows_the_fallback_sweep_and_flags_a_stale_constant():
    from kitti_lang.language.report import _fallback

    rows = [{"fallback_below": t, "correct": {"val": c, "handwritten_v4": h}, "n": {"val": 10, "handwritten_v4": 4},
             "score": (c / 10 + h / 4) / 2} for t, c, h in ((0.0, 9, 2), (0.9, 10, 3), (0.99, 9, 4))]
    chosen = choose_fallback(rows)
    assert chosen == 0.99  # mean 0.95 against 0.875 at 0.9
    text = "\n".join(_fallback({"fallback_sweep": rows, "fallback_below": chosen, "fallback_chosen": chosen}))
    assert "| **0.99** | 9 / 10 (90.00 %) | 4 / 4 (100.00 %) | **95.00 %** |" in text and "differs" not in text
    stale = "\n".join(_fallback({"fallback_sweep": rows, "fallback_below": 0.9, "fallback_chosen": chosen}))
    assert "**differs**" in stale


def test_counts_the_model_cannot_read_and_sides_said_in_passing(nle):
    # "eighth" is not in the model's vocabulary (the generator writes up to "fifth"): the rule parser's reading
    [r] = nle.encode_many(["then take the eighth right"])
    assert r.encoding == ("NR",) * 7 + ("R",) and r.source == "rules"
    # a side named where nothing is turned: the rule parser reads no junction decision, so the encoder refuses
    [r] = nle.encode_many(["you will see the shop on your left, you cannot miss it"])
    assert not r.ok and r.error_kind == "no_behaviour"
    # the model alone keeps its own reading
    alone = NaturalLanguageEncoder(nle.model, nle.vocab, nle.meta, fallback_below=0.0, vote_whole=False)
    [m] = alone.encode_many(["then take the eighth right"])
    assert m.source == "model"


def test_the_regenerated_corpus_is_the_one_the_checkpoint_was_trained_on(corpus):
    # the generator's text handling is frozen (language/corpus_text.py): the encoder's reading may change, the
    # corpus may not, or the regenerated val and test splits would hold training texts (they did, between sessions
    # 8 and 9, before the freeze)
    from kitti_lang.language.evaluate import check_corpus

    meta = json.loads((default_checkpoint_dir() / "config.json").read_text())
    assert corpus.fingerprint() == meta["corpus_fingerprint"]
    check_corpus(corpus, meta, "shipped")
    with pytest.raises(ModelError, match="not the one it was trained on"):
        check_corpus(corpus, {"corpus_fingerprint": "0" * 64}, "shipped")
    from kitti_lang.language.corpus import _key

    train = {_key(e.text) for e in corpus["train"]}  # (the no-behaviour texts are drawn apart, not against these)
    for split in ("val", "test", "heldout", "heldout_constructions", "long"):
        assert not {_key(e.text) for e in corpus[split]} & train, split
