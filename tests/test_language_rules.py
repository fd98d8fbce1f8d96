"""The rule-based reference parser on the paper's examples and the token conventions."""

from __future__ import annotations

import pytest

from kitti_lang.language.people import NO_BEHAVIOUR, PEOPLE_DEV
from kitti_lang.language.rules import parse

PAPER = [
    ("Take the first left at the crossroad followed by the third right", "L NR NR R"),
    ("take second right and then third left", "NR R NL NL L"),
    ("skip the first right and take the next one, take a right at the traffic signal", "NR R TR"),
    ("Follow the road until the junction and take right followed by a left in the next crossroad and keep going "
     "straight till you see the traffic signal and take a left at the signal.", "R L TL"),
    ("Please take the second left at the crossroad and then take right at the next intersection followed by a left.",
     "NL L R L"),
    ("Skip the first right and take the next one post that, take a right at the traffic signal.", "NR R TR"),
    ("skip the first right and take the next one", "NR R"),
    ("you should take the second right, not the first one", "NR R"),
    ("keep moving straight on the crossroads and then take a right", "NR R"),
]

CONVENTIONS = [
    ("take the third left", "NL NL L"),
    ("take the second left at the traffic lights", "TNL TL"),
    ("turn left at the second traffic light", "TNL TL"),
    ("Continue until the end of the road and turn right", "R"),
    ("take the first right and your destination is on the right", "R"),
    ("skip the first right and take the second", "NR R"),
    ("go straight at the next junction", "NL"),
    ("go straight at the signal, then turn left", "TNL L"),
    ("go straight, then turn left", "L"),
    ("go straight", "NL"),
    ("turn left after the lights", "TNL L"),
    ("don't turn left at the lights", "TNL"),
    ("pass two sets of lights and turn left at the third", "TNL TNL TL"),
]


@pytest.mark.parametrize("text,gold", PAPER + CONVENTIONS)
def test_paper_examples_and_conventions(text, gold):
    assert " ".join(parse(text).tokens) == gold


@pytest.mark.parametrize("text", NO_BEHAVIOUR + ("what is left", "is this the right car", "park on the left"))
def test_no_behaviour_is_not_invented(text):
    r = parse(text)
    assert r.tokens == ()
    assert not r.mentions_behaviour


def test_handwritten_set_mostly_parsed():
    ok = sum(" ".join(parse(t).tokens) == g for t, g in PEOPLE_DEV)
    assert ok / len(PEOPLE_DEV) >= 0.9
