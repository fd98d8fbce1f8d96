"""The clause splitter of the NLE (language/clauses.py), spelled-out numbers, and the side-by-side numpy decoder."""

from __future__ import annotations

import pytest
import torch

from kitti_lang.language.clauses import decode_clauses, repetition, split_clauses
from kitti_lang.language.model import GreedyOne, NLEModelConfig, Seq2Seq
from kitti_lang.language.text import normalise, split_words


def _clauses(text: str) -> list[str]:
    return [" ".join(c) for c in split_clauses(split_words(text))]


@pytest.mark.parametrize("text,clauses", [
    ("turn left, then right at the lights. Finally take the second left",
     ["turn left", "right at the lights", "take the second left"]),
    ("take the first right followed by a left at the junction and after that hang a right",
     ["take the first right", "a left at the junction", "hang a right"]),
    # no side before the cut: a travel phrase or a straight-through joins what follows (convention 4)
    ("drive up to the lights and turn left", ["drive up to the lights and turn left"]),
    ("turn left, go straight at the next junction, then turn right",
     ["turn left", "go straight at the next junction , then turn right"]),
    # no side after the cut, or a reference back: joined to what comes before
    ("skip the first right and take the second", ["skip the first right and take the second"]),
    ("skip the first left, then take the third left", ["skip the first left , then take the third left"]),
    ("go past the first left and the second left and then turn at the third left",
     ["go past the first left and the second left and then turn at the third left"]),
    ("pass two sets of lights and turn left at the third", ["pass two sets of lights and turn left at the third"]),
    ("turn right at the lights, then left at the next one", ["turn right at the lights , then left at the next one"]),
    ("turn left and your destination is on the right", ["turn left", "your destination is on the right"]),
    ("turn left, twice", ["turn left , twice"]),
])
def test_split_only_where_both_sides_stand_alone(text, clauses):
    assert _clauses(text) == clauses


def test_split_keeps_every_word_but_the_cut_words():
    words = split_words("Turn left, then right. Then, after that, go past one signal and turn right at the next signal")
    assert [" ".join(c) for c in split_clauses(words)] == [
        "turn left", "right", "go past one signal and turn right at the next signal"]
    assert split_clauses([]) == []
    assert split_clauses(["left"]) == [["left"]]


@pytest.mark.parametrize("text,rest,n", [
    ("turn left twice", "turn left", 2), ("take a right three times in a row", "take a right", 3),
    ("make a left four times one after the other", "make a left", 4), ("take two lefts", "take a left", 2),
    ("go past two lefts", "go past two lefts", 1), ("turn left, then right twice", "turn left , then right twice", 1),
    ("pass two junctions", "pass two junctions", 1),
])
def test_repetition_is_read_off_the_clause(text, rest, n):
    w, k = repetition(split_words(text))
    assert (" ".join(w), k) == (rest, n)


def test_decode_clauses_repeats_and_repairs():
    table = {"turn left": ("L",), "right": (), "turn left then right": ("L", "R"), "runaway": ("L",) * 16,
             "turn left runaway": ("L", "L")}

    def dec(sources):
        return [(table.get(" ".join(s), ("?",)), 0.5) for s in sources]

    assert decode_clauses(split_words("turn left twice"), dec) == ([("L", "L")], 0.5)
    # "right" alone comes out empty: read with the clause before it, cut words included
    assert decode_clauses(split_words("turn left then right"), dec)[0] == [("L", "R")]
    # repeated, it is the next right, repeated
    assert decode_clauses(split_words("turn left then right twice"), dec)[0] == [("L",), ("R", "R")]
    toks, _ = decode_clauses(split_words("turn left, runaway left"), dec)
    assert toks[-1] != ("L",) * 16


def test_spelled_out_distances_are_numbers():
    assert normalise("in two hundred meters turn left") == ["in", "<num>", "meters", "turn", "left"]
    assert normalise("after a hundred and fifty feet, or fifty yards") == ["after", "<num>", "feet", ",", "or",
                                                                          "<num>", "yards"]
    assert normalise("pass two junctions") == ["pass", "two", "junctions"]


@pytest.mark.parametrize("compiled", [False, None])  # the numpy decoder, and the numba one where it imports
def test_side_by_side_decoder_matches_one_by_one(compiled):
    """GreedyOne.decode_many (clauses of different lengths in one loop) gives decode's encodings
    (random weights, so argmaxes are near ties: a strict check)."""
    torch.manual_seed(5)
    for feeding in (False, True):
        m = Seq2Seq(NLEModelConfig(embedding_dim=24, hidden_size=32, input_feeding=feeding), 50).eval()
        for p in m.parameters():
            p.data.mul_(3.0)
        one = GreedyOne(m, compiled=compiled)
        g = torch.Generator().manual_seed(1)
        sources = [torch.randint(2, 50, (n,), generator=g).tolist() for n in (1, 7, 3, 19, 12)]
        many = one.decode_many(sources)
        for s, d in zip(sources, many):
            ref = one.decode(s)
            assert d.ids == ref.ids
            assert d.prob == pytest.approx(ref.prob, rel=1e-3)


@pytest.mark.parametrize("compiled", [False, None])
@pytest.mark.parametrize("attention,layers,bidirectional,feeding", [
    ("local-p", 2, True, False), ("local-p", 1, True, True), ("local-m", 3, False, False), ("global", 2, True, True),
])
def test_side_by_side_decoder_matches_torch(attention, layers, bidirectional, feeding, compiled):
    """GreedyOne.decode_many on sources of different lengths (the encoder loop runs to the longest one,
    each source's state is read at its own end, padding never attended) gives the torch decoder's
    encodings of each source alone, for every attention and encoder wiring."""
    torch.manual_seed(11)
    cfg = NLEModelConfig(embedding_dim=24, hidden_size=32, num_layers=layers, attention=attention, window=3,
                         bidirectional_encoder=bidirectional, input_feeding=feeding)
    m = Seq2Seq(cfg, 50).eval()
    for p in m.parameters():
        p.data.mul_(3.0)
    one = GreedyOne(m, compiled=compiled)
    g = torch.Generator().manual_seed(2)
    for _ in range(4):
        sources = [torch.randint(2, 50, (n,), generator=g).tolist() for n in (9, 1, 14, 4)]
        many = one.decode_many(sources)
        for s, d in zip(sources, many):
            [ref] = m.greedy(torch.tensor([s]), torch.tensor([len(s)]))
            assert d.ids == ref.ids, (s, d, ref)
            assert d.prob == pytest.approx(ref.prob, rel=1e-3)


@pytest.mark.parametrize("text,clauses", [
    # "now" / "next" before a verb start a direction; after a determiner they are part of it
    ("take a left now take a right", ["take a left", "take a right"]),
    ("go left next take the second right", ["go left", "take the second right"]),
    ("take the next turn on your left", ["take the next turn on your left"]),
    ("turn right now", ["turn right now"]),
    ("turn right subsequently turn left", ["turn right", "turn left"]),
    # sequencing phrases and fillers at the start (and cut words at the end) are not read by the model
    ("turn left. Once that's done, take the second right", ["turn left", "take the second right"]),
    ("turn left and once you've done that turn right", ["turn left", "turn right"]),
    ("take a left and then, um, take a right", ["take a left", "take a right"]),
    ("okay so take the left, then you know turn right", ["take the left", "turn right"]),
    ("right", ["right"]),
])
def test_sequencing_phrases_and_fillers(text, clauses):
    assert _clauses(text) == clauses
