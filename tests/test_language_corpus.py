"""Token conventions, corpus generator (determinism, sizes, held-out template split)."""

from __future__ import annotations

import pytest

from kitti_lang.language.corpus import (CorpusConfig, FAMILIES, fresh_training_examples, generate, heldout_templates,
                                       split_templates)
from kitti_lang.language.text import normalise, split_words, SpellFixer
from kitti_lang.language.tokens import MAX_ENCODING_LEN, TOKENS, Step, check_encoding, steps_to_tokens

SMALL = CorpusConfig(seed=3, n_train=400, n_val=50, n_test=50, n_heldout=150, n_heldout_constructions=150, n_long=60,
                     n_null_train=20, n_null_eval=20)


def test_nth_turn_is_skips_then_turn():
    assert steps_to_tokens([Step("turn", "L", 2)]) == ("NL", "NL", "L")
    assert steps_to_tokens([Step("turn", "R", 1, signal=True)]) == ("TNR", "TR")


def test_straight_side_comes_from_next_turn_then_previous_then_left():
    assert steps_to_tokens([Step("straight", None, 1), Step("turn", "R")]) == ("NR", "R")  # paper: NR R
    assert steps_to_tokens([Step("turn", "R"), Step("straight", None, 2)]) == ("R", "NR", "NR")
    assert steps_to_tokens([Step("straight", None, 1, signal=True)]) == ("TNL",)


def test_check_encoding_names_bad_token():
    assert check_encoding(["L", "TNR"]) == ("L", "TNR")
    with pytest.raises(ValueError, match="'X'"):
        check_encoding(["L", "X"])


def test_normalise_numerals_and_typos():
    assert split_words("Take the 2nd RIGHT, then 3 lefts!") == [
        "take", "the", "second", "right", ",", "then", "three", "lefts", "!"]
    fixer = SpellFixer({"right": 50, "second": 50, "intersection": 50, "the": 50})
    assert normalise("the secnod rigth intersecton", fixer) == ["the", "second", "right", "intersection"]
    assert normalise("the zebra", fixer) == ["the", "<unk>"]


def test_corpus_is_deterministic_for_a_seed():
    a, b = generate(SMALL), generate(SMALL)
    assert [(e.text, e.tokens) for e in a["train"]] == [(e.text, e.tokens) for e in b["train"]]
    assert [(e.text, e.tokens) for e in a["heldout"]] == [(e.text, e.tokens) for e in b["heldout"]]
    c = generate(SMALL.model_copy(update={"seed": 4}))
    assert [e.text for e in c["train"]][:20] != [e.text for e in a["train"]][:20]


def test_corpus_sizes_lengths_and_vocabulary():
    c = generate(SMALL)
    assert [len(c[s]) for s in ("train", "val", "test", "heldout")] == [400, 50, 50, 150]
    for split in ("train", "val", "test", "heldout"):
        for e in c[split]:
            assert 1 <= len(e.tokens) <= MAX_ENCODING_LEN
            assert set(e.tokens) <= set(TOKENS)
            assert len(e.text.split()) <= SMALL.max_words
    assert all(e.tokens == () for e in c["null_train"] + c["null_eval"])
    # real variety: numerals, skipping, signal words, sequencing words all occur
    text = " ".join(e.text.lower() for e in c["train"])
    for w in ("2nd", "skip", "ignore", "followed by", "traffic light", "intersection", "then"):
        assert w in text, w


def test_texts_are_unique_across_splits():
    c = generate(SMALL)
    keys = [" ".join(w for w in split_words(e.text) if w.isalpha()) for s in ("train", "val", "test", "heldout")
            for e in c[s]]
    assert len(keys) == len(set(keys))


def test_heldout_templates_never_reach_training_splits():
    c = generate(SMALL)
    held = heldout_templates(SMALL.heldout_every)
    assert held
    for split in ("train", "val", "test"):
        for e in c[split]:
            assert not set(e.templates) & held, (split, e.text)
    for e in c["heldout"]:
        assert set(e.templates) & held, e.text
    # every family keeps training templates and has held-out ones
    for name, ts in FAMILIES.items():
        tr, ho = split_templates(ts, SMALL.heldout_every)
        assert tr and ho and not set(tr) & set(ho), name


def test_fresh_training_examples_are_new_seeded_and_never_evaluation_texts():
    c = generate(SMALL)
    a, b = fresh_training_examples(c, 300, 1), fresh_training_examples(c, 300, 1)
    assert [(e.text, e.tokens) for e in a] == [(e.text, e.tokens) for e in b]
    other = fresh_training_examples(c, 300, 2)
    assert [e.text for e in other][:20] != [e.text for e in a][:20]

    def key(e):
        return " ".join(w for w in split_words(e.text) if w.isalpha())

    evaluation = {key(e) for s in ("val", "test", "heldout") for e in c[s]}
    held = heldout_templates(SMALL.heldout_every)
    assert len({key(e) for e in a}) == len(a)
    for e in a + other:
        assert key(e) not in evaluation, e.text
        assert not set(e.templates) & held, e.text
        assert 1 <= len(e.tokens) <= MAX_ENCODING_LEN and e.split == "train"


def test_heldout_constructions_never_reach_training_and_fill_their_split():
    from kitti_lang.language.constructions import HELDOUT_CONSTRUCTIONS

    c = generate(SMALL)

    def constructions(e):
        return {t.split("#")[0][3:] for t in e.templates if t.startswith("cx/")}

    used_in_training = set()
    for split in ("train", "val", "test", "heldout", "long"):
        for e in c[split]:
            assert not constructions(e) & HELDOUT_CONSTRUCTIONS, (split, e.text)
            used_in_training |= constructions(e)
    assert len(c["heldout_constructions"]) == SMALL.n_heldout_constructions
    seen = set()
    for e in c["heldout_constructions"]:
        assert constructions(e) & HELDOUT_CONSTRUCTIONS, e.text
        seen |= constructions(e) & HELDOUT_CONSTRUCTIONS
    assert seen == HELDOUT_CONSTRUCTIONS
    # the training splits do use the other constructions (repetitions, lists of passed turns, ...)
    assert {"repeat_twice", "repeat_times", "repeat_plural", "pass_list", "without_turning"} <= used_in_training
    for e in fresh_training_examples(c, 300, 1, 0.3, 0.2):
        assert not constructions(e) & HELDOUT_CONSTRUCTIONS, e.text


def test_long_plan_split_has_10_to_15_tokens():
    c = generate(SMALL)
    assert len(c["long"]) == SMALL.n_long
    assert all(10 <= len(e.tokens) <= MAX_ENCODING_LEN for e in c["long"])
    assert max(len(e.tokens) for e in c["long"]) == MAX_ENCODING_LEN
    assert all(len(e.text.split()) <= SMALL.max_words for e in c["long"])


def test_repetitions_expand_to_repeated_tokens():
    import random

    from kitti_lang.language.corpus import realise

    plan = [Step("turn", "L", 0, False)] * 3 + [Step("turn", "R", 0, True)]
    texts = set()
    for seed in range(200):
        text, used = realise(plan, random.Random(seed), 5)
        if any(u.startswith("cx/repeat") for u in used):
            texts.add(text.lower())
    assert steps_to_tokens(plan) == ("L", "L", "L", "TR")
    assert any("three times" in t or "3 times" in t or "three lefts" in t for t in texts), texts


def test_clause_plans_are_short_training_examples_of_one_or_two_decisions():
    """fresh_clause_share: one clause of a longer instruction (one decision, sometimes two), drawn like the
    other fresh examples: training templates and constructions only, never an evaluated text."""
    from kitti_lang.language.constructions import HELDOUT_CONSTRUCTIONS

    c = generate(SMALL)
    clauses = fresh_training_examples(c, 300, 1, clause_share=1.0)
    assert [e.text for e in clauses] == [e.text for e in fresh_training_examples(c, 300, 1, clause_share=1.0)]
    plain = fresh_training_examples(c, 300, 1)
    assert [e.text for e in plain] == [e.text for e in fresh_training_examples(c, 300, 1, 0.0, 0.0, 0.0)]

    def words(es):
        return sum(len(e.text.split()) for e in es) / len(es)

    assert words(clauses) < 0.75 * words(plain)
    evaluation = {" ".join(w for w in split_words(e.text) if w.isalpha()) for s in ("val", "test", "heldout")
                  for e in c[s]}
    held = heldout_templates(SMALL.heldout_every)
    for e in clauses:
        assert " ".join(w for w in split_words(e.text) if w.isalpha()) not in evaluation, e.text
        assert not set(e.templates) & held, e.text
        assert not {t.split("#")[0][3:] for t in e.templates if t.startswith("cx/")} & HELDOUT_CONSTRUCTIONS
        assert 1 <= len(e.tokens) <= MAX_ENCODING_LEN
    with pytest.raises(ValueError):
        fresh_training_examples(c, 10, 1, 0.5, 0.3, 0.4)
