"""The clause splitter of the NLE (language/clauses.py), spelled-out numbers, and the side-by-side numpy decoder."""

from __future__ import annotations

import pytest
import torch

from kitti_lang.language.clauses import decode_clauses, repetition, signals_as_junctions, split_clauses, with_verb
from kitti_lang.language.model import GreedyOne, NLEModelConfig, Seq2Seq
from kitti_lang.language.text import canonicalise, normalise, split_words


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
    # "the next one" after a turn at lights is the next lights (text._run_on), a clause of its own
    ("turn right at the lights, then left at the next one", ["turn right at the lights", "left at the next lights"]),
    ("turn right at the junction, then left at the next one", ["turn right at the junction , then left at the next one"]),
    # an arrival is not a direction: left out, so its side is no turn nor the side of a straight-through
    ("turn left and your destination is on the right", ["turn left"]),
    ("turn right, drive past one junction and it's the building on the left",
     ["turn right", "drive past one junction"]),
    ("second right turn the destination will be on your right", ["second right turn"]),
    # so is a travel phrase between two directions (convention 5); alone it is the instruction
    ("grab the fourth left. after this at the lights, don't turn left, carry on straight. once that's done, "
     "head left at the first signals", ["grab the fourth left", "at the lights , don't turn left",
                                         "head left at the first signals"]),
    ("turn left, keep following the road, then turn right", ["turn left", "turn right"]),
    ("go straight", ["go straight"]),
    # a trailing correction adds nothing to the clause before it
    ("take the third right, not the first two and then a right at the lights",
     ["take the third right , not the first two", "a right at the lights"]),
    ("turn left, twice", ["turn left , twice"]),
    # found on the hand-written validation set v3-val: a landmark passed is no junction passed; "one more junction"
    # says what it passes (it does not refer back); "right, so" is a discourse word; "it's the second left" a turn
    ("carry on past the petrol station and turn right at the next lights", ["turn right at the next lights"]),
    ("right so head up the hill, past the pub, and take the first left", ["take the first left"]),
    ("turn left, cross one more junction, then right", ["turn left", "cross one more junction , then right"]),
    ("turn left, cross two more, then right", ["turn left , cross two more", "right"]),
    ("turn right and then it's the second left", ["turn right", "the second left"]),
])
def test_split_only_where_both_sides_stand_alone(text, clauses):
    assert _clauses(text) == clauses


def test_a_count_of_junctions_is_not_a_bare_count():
    # "twice" / "three times" refer back to the clause before; "cross three junctions" is a direction of its own
    words = canonicalise(split_words("a left at the lights, and then cross three junctions, then turn right"))
    assert [" ".join(c) for c in split_clauses(words)] == ["a left at the signal", "cross three junction , then turn right"]
    assert [" ".join(c) for c in split_clauses(split_words("turn left, three times"))] == ["turn left , three times"]


def test_split_keeps_every_word_but_the_cut_words():
    words = split_words("Turn left, then right. Then, after that, go past one signal and turn right at the next signal")
    assert [" ".join(c) for c in split_clauses(words)] == [
        "turn left", "right", "go past one signal and turn right at the next signal"]
    assert split_clauses([]) == []
    assert split_clauses(["then", ","]) == [["then", ","]]  # only sequencing words: one clause, as before
    assert split_clauses(["left"]) == [["left"]]


@pytest.mark.parametrize("text,source", [
    ("second right", "take the second right"), ("the first on the left", "take the first on the left"),
    ("third left at the lights", "take the third left at the lights"), ("take the second right", "take the second right"),
    ("turn right at the second", "turn right at the second"), ("second junction", "second junction"),
    ("second right turn", "take the second right turn"), ("second junction turn left", "second junction turn left"),
])
def test_a_turn_named_by_its_ordinal_alone_is_read_as_a_direction(text, source):
    assert " ".join(with_verb(split_words(text))) == source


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
             "turn left runaway": ("L", "L"), "turn left , right , turn left": ("?",)}

    def dec(sources):
        return [(table.get(" ".join(s), ("?",)), 0.5) for s in sources]

    assert decode_clauses(split_words("turn left twice"), dec) == ([("L", "L")], 0.5)
    # "right" after a direction is one, even when the model reads it as nothing
    assert decode_clauses(split_words("turn left then right"), dec)[0] == [("L",), ("R",)]
    # first, "right" alone comes out empty (it is as often an answer): read with the clause after it, cut words included
    table["right then turn left"] = ("R", "L")
    assert decode_clauses(split_words("right then turn left"), dec)[0] == [("R", "L")]
    # repeated, it is the next right, repeated
    assert decode_clauses(split_words("turn left then right twice"), dec)[0] == [("L",), ("R", "R")]
    # a bare side between directions is a direction, even when the model reads it as nothing
    assert decode_clauses(split_words("turn left, right, turn left"), dec)[0] == [("L",), ("R",), ("L",)]
    toks, _ = decode_clauses(split_words("turn left, runaway left"), dec)
    assert toks[-1] != ("L",) * 16


def test_signals_are_read_as_junctions_with_t_before_each_token():
    table = {"turn right at the next two signal": ("TNR", "TR"), "turn right at the next two junction": ("R", "R"),
             "turn left after the signal": ("TNL", "L"), "turn left after the junction": ("NL", "L"),
             "turn left at the junction": ("L",), "go past the signal": ("TNL",), "go past the junction": ("TNL",)}
    seen = []

    def dec(sources):
        seen.append([" ".join(s) for s in sources])
        return [(table[" ".join(s)], 0.5) for s in sources]

    read = signals_as_junctions(dec)
    # every decision at a signal: the junction reading's tokens, each with "T"
    assert read([["turn", "right", "at", "the", "next", "two", "signal"]]) == [(("TR", "TR"), 0.5)]
    # both readings of a clause go to the model in one call, after the clauses themselves
    assert seen[-1] == ["turn right at the next two signal", "turn right at the next two junction"]
    # a turn at a plain junction after a signal: the first reading stands
    assert read([["turn", "left", "after", "the", "signal"]]) == [(("TNL", "L"), 0.5)]
    # no signal: read once
    assert read([["turn", "left", "at", "the", "junction"]]) == [(("L",), 0.5)]
    assert seen[-1] == ["turn left at the junction"]
    # a junction reading that still says "T" (the model did not read it as plain junctions): the first reading
    assert read([["go", "past", "the", "signal"]]) == [(("TNL",), 0.5)]


def test_the_encoder_reads_repeated_signals_as_repeated_decisions():
    from kitti_lang.language.encode import NaturalLanguageEncoder

    enc = NaturalLanguageEncoder.load()
    assert enc.encode("turn right at the next three stoplights") == ("TR", "TR", "TR")
    assert enc.encode("turn right at the third set of lights") == ("TNR", "TNR", "TR")
    assert enc.encode("turn left after the lights") == ("TNL", "L")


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
def test_side_by_side_decoder_matches_torch(attention, layers, bidirectional, feeding, compiled, sharp_seq2seq):
    """GreedyOne.decode_many on sources of different lengths (the encoder loop runs to the longest one,
    each source's state is read at its own end, padding never attended) gives the torch decoder's
    encodings of each source alone, for every attention and encoder wiring."""
    m = sharp_seq2seq(attention, layers, bidirectional, feeding, seed=11)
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


def test_held_out_constructions_are_scored_one_by_one():
    from types import SimpleNamespace

    from kitti_lang.language.corpus import Example
    from kitti_lang.language.evaluate import by_construction
    from kitti_lang.language.report import _accuracy_table

    ex = [Example("a", ("TL", "TL"), "heldout_constructions", ("vp/turn1#x", "cx/repeat_signal#y")),
          Example("b", ("NL", "L"), "heldout_constructions", ("cx/side_number#z",)),
          Example("c", ("NL", "NL", "R"), "heldout_constructions", ("cx/side_number#z", "cx/repeat_twice#w"))]
    res = [SimpleNamespace(encoding=("TL", "TL")), SimpleNamespace(encoding=None), SimpleNamespace(encoding=("NL", "NL", "R"))]
    by = by_construction(ex, res)
    assert by["repeat_signal"] == {"n": 1, "exact_match": 1.0}
    assert by["side_number"] == {"n": 2, "exact_match": 0.5}
    assert by["pass_list_junc"] == {"n": 0, "exact_match": 0.0}
    table = "\n".join(_accuracy_table({"splits": {}, "heldout_by_construction": by}))
    assert "| side_number | 2 | 50.00 % |" in table


def test_you_will_see_is_an_arrival_unless_it_names_the_place_ahead():
    from kitti_lang.language.clauses import arrival

    assert not arrival(["you'll", "see", "some", "signal"])  # the place ahead (canonical "signal")
    assert arrival(["you'll", "see", "it"])  # the goal
