"""Seeded generator of (instruction, Table I encoding) pairs, with a held-out template split.

An instruction is made in two stages:

1. a *plan*: 1-5 junction decisions (:class:`~kitti_lang.language.tokens.Step`), whose tokens follow the
   conventions of :mod:`kitti_lang.language.tokens`;
2. a *realisation*: each decision is phrased with a template of its family (turn / turn at a signal /
   straight / straight at a signal; first or Nth), steps are joined with sequencing words, and
   travel phrases, politeness, arrival filler, capitals, punctuation and typos are added.

Templates are strings with slots (``{side}``, ``{ord}``, ``{junc}``, ...) and alternations ``(a|b|)``.
Every fifth template of each family (and of the connectors, prefixes and fillers) is *held out*: the
train / val / test splits never use one; the ``heldout`` split uses at least one held-out step template
in every instruction, so it measures generalisation to phrasings the model never saw.

The ``null`` examples name no behaviour (gibberish, chit-chat, filler or travel only) and have an empty
encoding; a few are mixed into training so the model can say "nothing here", and ``null_eval`` measures
how often that is recognised.
"""

from __future__ import annotations

import random
import re
from dataclasses import dataclass, field
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from kitti_lang.language.constructions import (
    CONSTRUCTIONS,
    HELDOUT_CONSTRUCTIONS,
    PASS_VERBS,
    PASS_VERBS_JUNC,
    applicable,
    pass_list,
    pass_list_junc,
)
from kitti_lang.language.corpus_text import split_words
from kitti_lang.language.tokens import MAX_ENCODING_LEN, Step, steps_to_tokens

SIDE_WORD = {"L": "left", "R": "right"}
ORD = ["first", "second", "third", "fourth", "fifth", "sixth"]
ORD_NUM = ["1st", "2nd", "3rd", "4th", "5th", "6th"]
COUNT = ["one", "two", "three", "four", "five", "six"]


class CorpusConfig(BaseModel):
    """Sizes and knobs of the generated corpus (the paper: 15,000 / 2,500 / 2,500)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    seed: int = 0
    n_train: int = Field(15000, ge=1)
    n_val: int = Field(2500, ge=1)
    n_test: int = Field(2500, ge=1)
    n_heldout: int = Field(2500, ge=1)
    n_heldout_constructions: int = Field(2500, ge=1, description="instructions with a held-out construction")
    n_long: int = Field(1000, ge=1, description="instructions with 10-15 tokens (LONG_PLAN_TOKENS)")
    main_long_share: float = Field(0.03, ge=0, le=1, description="share of long plans in train/val/test")
    n_null_train: int = Field(600, ge=0, description="no-behaviour examples mixed into training")
    n_null_eval: int = Field(300, ge=0)
    heldout_every: int = Field(5, ge=2, description="every Nth template of a family is held out")
    typo_rate: float = Field(0.012, ge=0, le=0.2, description="chance per word (4+ letters) of a typo")
    max_words: int = Field(140, ge=1, description="longest instruction, in words")


# --------------------------------------------------------------------------------------------------
# lexicon (slot -> choices); a choice may itself contain slots and alternations

LEX: dict[str, list[str]] = {
    "junc1": ["junction", "intersection", "crossroad", "crossroads", "crossing", "corner",
              "cross street", "four way", "junction", "intersection", "t junction", "crossroad"],
    "juncs": ["junctions", "intersections", "crossroads", "crossings", "corners", "cross streets",
              "junctions", "intersections"],
    "sig1": ["traffic light", "traffic lights", "traffic signal", "signal", "lights", "stoplight",
             "stop light", "light", "signals", "set of lights", "traffic signals", "red light",
             "traffic light", "lights", "signal light", "traffic lights"],
    "sigs": ["traffic lights", "signals", "traffic signals", "sets of lights", "stoplights", "lights",
             "sets of traffic lights", "stop lights", "traffic lights"],
    "next": ["next", "next", "next", "first", "upcoming", "coming", "", "nearest"],
    "turnv": ["turn", "turn", "turn", "turn", "go", "head", "swing", "veer", "bear", "steer", "turn off"],
    "take": ["take", "take", "take", "make", "get", "hang", "grab", "do", "pick"],
    "takeo": ["take", "take", "take", "make", "use", "get", "go into", "turn into", "pick"],
    "det": ["a", "the", "a", "a", "the", ""],
    "landmark": ["church", "school", "gas station", "petrol station", "bank", "hospital", "supermarket",
                 "post office", "bakery", "pharmacy", "bridge", "big tree", "museum", "mcdonald's", "library",
                 "fire station", "hotel", "garage", "shopping mall", "cafe"],
    "street_name": ["main street", "oak avenue", "high street", "park road", "elm street", "king's road",
                    "the highway", "the main road", "station road", "church lane", "market street", "the avenue"],
    "straight": ["go straight", "keep going straight", "continue straight", "drive straight", "keep straight",
                 "carry straight on", "go straight ahead", "head straight", "keep moving straight",
                 "proceed straight", "stay straight", "carry on straight", "go straight on",
                 "just go straight", "continue straight ahead", "drive straight on", "keep driving straight",
                 "go forward", "move straight", "go straight", "keep going", "continue"],
    "skipv": ["skip", "ignore", "pass", "miss", "go past", "drive past", "don't take", "do not take",
              "avoid", "leave", "pass by", "don't turn into", "skip", "ignore"],
    "road": ["road", "street", "turn", "turning", "side street", "side road", "lane", "exit", "opening",
             "way", "road", "street"],
    "num": ["100", "200", "50", "300", "a hundred", "fifty", "150", "500", "two hundred", "400"],
    "unit": ["meters", "metres", "m", "yards", "feet"],
    "travel": [
        "follow the road", "follow this road", "stay on this road", "keep going", "keep driving",
        "drive on for a bit", "continue along the road", "head down the street", "go down this road",
        "continue for about {num} {unit}", "drive for a while", "go straight for {num} {unit}",
        "go straight for a while", "carry on down the road", "go ahead for a bit", "keep following the road",
        "drive along this street", "stay on the main road", "continue on", "move forward a little",
    ],
    "travel_junc": [
        "follow the road until the {junc1}", "go straight until you reach the {junc1}",
        "keep going straight until the {junc1}", "drive up to the {junc1}", "continue till the {junc1}",
        "follow the road till you get to the {junc1}", "keep driving until you see a {junc1}",
        "go on until the {junc1}", "head to the {junc1}", "drive to the next {junc1}",
        "keep going until you come to the {junc1}", "proceed to the {junc1}",
    ],
    "travel_end": [
        "continue until the end of the road", "go to the end of the road", "drive until the road ends",
        "follow the road to the end", "keep going till the end of the street", "go straight to the end of the road",
        "drive to the end of this road", "head to the end of the street", "continue to the t junction",
        "go all the way to the end", "follow this street until it ends", "keep going until you can't go straight",
    ],
    "polite": ["please", "please", "could you", "can you", "can you please", "would you", "kindly", "hey,",
               "ok,", "okay so", "alright,", "so", "well,", "um,", "i'd like you to", "you need to",
               "you have to", "you should", "you'll want to", "we need to", "i want you to", "now", "first,",
               "from here,", "right, so", "so basically", "ok so", "driver,", "listen,", "go ahead and",
               "just", "could you please"],
    "suffix": ["please", "thanks", "thank you", "if you can", "when it's safe", "thanks a lot", "cheers",
               "ok", "and you are done", "and that's it", "and stop there", "and you have arrived",
               "and you'll reach your destination", "and you're there", "then stop", "then pull over",
               "and stop at the building", "your destination is on the {side}", "the destination will be on your {side}",
               "you'll see it on your {side}", "it's the building on the {side}", "park on the {side}",
               "stop on the {side} side of the road", "and our destination is on the {side}",
               "the place is on your {side}", "and you will find it on the {side}", "then park"],
    "mid": ["carefully", "slowly", "", "", "", "", "", "", "immediately", "right away"],
}

# step templates per family; "[k1]" / "[k2+]" / "[c1]" / "[c2+]" tags restrict a template to a count
FAMILIES: dict[str, list[str]] = {
    # first turn to a side, no signal: tokens "L" / "R"
    "turn1": [
        "{take} {det} {side}{atj1}", "{take} the first {side}{atj}", "{take} the next {side}{atj}",
        "{turnv} {side}{atj1}", "{turnv} {side} at the {next} {junc1}", "at the {next} {junc1}(,|) {turnv} {side}",
        "at the {next} {junc1} {take} {det} {side}", "{take} {det} {side} turn{atj1}", "make a {side} turn{atj1}",
        "{turnv} to the {side}{atj1}", "hang a {side}", "{take} the first {road} on the {side}",
        "{take} the first {road} to the {side}", "{take} the next {road} on your {side}",
        "when you reach the {junc1}(,|) {turnv} {side}", "when you get to the {next} {junc1} {take} a {side}",
        "once you hit the {junc1}(,|) {turnv} {side}", "{turnv} {side} as soon as you can",
        "{take} the first available {side}", "{take} the first {side} you see", "{side}",
        "{side} at the {next} {junc1}", "{turnv} {side} into the first {road}", "{take} the first {side} hand turn",
        "{turnv} {side} at the end of the road", "at the end of the (road|street)(,|) {turnv} {side}",
        "{travel_end} and {turnv} {side}", "{travel_end}(,|) then {take} {det} {side}",
        "{travel_junc} and {turnv} {side}", "{travel_junc}(,|) then {take} {det} {side}",
        "{travel_junc} and {take} a {side} there", "{turnv} {side} at the {junc1} (ahead|in front of you)",
        "make a {side}", "{turnv} {side} when you (reach|get to) the {junc1}", "{take} your first {side}",
        "{turnv} {side} onto the (main road|next street|road)", "(go|turn) {side} (here|now)",
        "{take} the {side} (turn|) coming up", "you('ll| will) (need to|have to) {turnv} {side}",
        "{side} turn{atj1}", "{turnv} {side} at the first (opportunity|chance)",
        "{turnv} {side} (at|by|after|just after|past) the {landmark}", "(after|past) the {landmark}(,|) {take} the first {side}",
        "in {num} {unit}(,|) {turnv} {side}", "after (about|) {num} {unit}(,|) {turnv} {side}",
        "{turnv} {side} onto {street_name}", "{take} {det} {side} (onto|into) {street_name}",
        "{take} the first on the {side}", "{turnv} {side} (in|after) {num} {unit}",
        "{turnv} {side} when you see the {landmark}",
    ],
    # Nth turn to a side (n >= 2): (n-1) x N? then ?
    "turnn": [
        "{take} the {ord} {side}{atj}", "{take} the {ord} {side} turn", "{takeo} the {ord} {road} on the {side}",
        "{takeo} the {ord} {road} to your {side}", "{turnv} {side} at the {ord} {junc1}",
        "{turnv} {side} on the {ord} {junc1}", "at the {ord} {junc1}(,|) {turnv} {side}",
        "at the {ord} {junc1} {take} {det} {side}", "{turnv} {side} at the {ord} (opportunity|chance)",
        "{skipv} the {firstk} {sidek} and {take} the next one", "{skipv} the {firstk} {sidek}(,|) {take} the next one",
        "{skipv} the {firstk} {sidek} and {take} the {ord}", "{skipv} the {firstk} {sidek} and {take} the {ord} one",
        "don't take the {firstk} {sidek}(,|) take the {ord}", "[k1] {take} the {ord} {side}, not the first one",
        "[k2+] {take} the {ord} {side}, not the {firstk}", "[k1] not the first {side} but the {ord}",
        "pass {kc} {sidek} and then {turnv} {side}", "go past {kc} {sidek} and {take} the next {side}",
        "ignore the {firstk} {sidek} and {turnv} {side} at the next one", "[k1] {take} the {side} after the next one",
        "{take} the {ord} {side} you see", "{ord} {side}", "{take} the {ord} {side} hand turn",
        "{turnv} {side} at the {ord} {road}", "[k1] skip the first {side} and {take} the second",
        "[k1] you should take the second {side}, not the first one", "{turnv} {side} at {junc1} number {nc}",
        "when you reach the {ord} {junc1}(,|) {turnv} {side}", "{take} the {ord} available {side}",
        "[k1] {take} not the first but the second {side}", "[k1] {take} the {side} after the first one",
        "{turnv} {side} on the {ord} {road}", "count {nc} {side}s and take the last one",
        "{take} the {ord} {road} (on|to) the {side} hand side", "{side} at the {ord} {junc1}",
        "{take} the {ord} (turn|turning|road) {side}", "{take} the {ord} on the {side}",
        "{take} the {ord} {side} (after|past) the {landmark}", "{takeo} the {ord} {side} onto {street_name}",
        "[k1] don't turn at the first {junc1}(,|) {turnv} {side} at the second (one|)",
        "[k1] {skipv} the first {junc1} and {turnv} {side} at the second (one|)",
        "[k2+] {straight} through the {firstk} {junck} and {turnv} {side} at the {ord}",
        "[k2+] pass the {firstk} {junck}(,| and) {turnv} {side} at the {ord} one",
        "[k1] go through the first {junc1}(,|) then {take} {det} {side} at the second",
    ],
    # first turn at a signal: "TL" / "TR"
    "sig1": [
        "{turnv} {side} at the {sig1}", "{take} {det} {side} at the {sig1}", "{take} the first {side} at the {sig1}",
        "at the {sig1}(,|) {turnv} {side}", "at the {next} {sig1} {take} {det} {side}",
        "when you reach the {sig1}(,|) {turnv} {side}", "when you get to the {sig1} {take} a {side}",
        "once you see the {sig1}(,|) {turnv} {side}", "{turnv} {side} at the {next} {sig1}",
        "{take} a {side} turn at the {sig1}", "keep going till you see the {sig1} and {take} a {side}",
        "keep going straight till you see the {sig1} and {take} a {side} at the {sig1}",
        "follow the road to the {sig1} and {turnv} {side}", "drive up to the {sig1} then {turnv} {side}",
        "{side} at the {sig1}", "make a {side} at the {sig1}", "{turnv} {side} at the first {sig1}",
        "{turnv} {side} where the {sig1} (is|are)", "{turnv} {side} at the junction with the {sig1}",
        "at the {junc1} with the {sig1}(,|) {turnv} {side}", "go until the {sig1} and {turnv} {side} there",
        "{turnv} {side} at the {sig1} (ahead|up ahead|in front)", "{take} the {side} at the {next} {sig1}",
        "{turnv} {side} when you reach the {sig1}", "at the {sig1} you (need to|should|have to) {turnv} {side}",
        "continue to the {sig1}(,|) then {turnv} {side}", "{take} a {side} at the first {sig1} you see",
    ],
    # turn at the Nth signal: (n-1) x TN? then T?
    "sign": [
        "{turnv} {side} at the {ord} {sig1}", "at the {ord} {sig1}(,|) {turnv} {side}",
        "{take} the {ord} {side} at the {sig1}", "{take} {det} {side} at the {ord} {sig1}",
        "{skipv} the {firstk} {sigk} and {turnv} {side} at the next one",
        "go through {kc} {sigk} and {turnv} {side} at the next one",
        "pass {kc} {sigk} and {turnv} {side} at the {next} {sig1}", "{turnv} {side} at the {ord} set of lights",
        "when you reach the {ord} {sig1}(,|) {turnv} {side}", "{side} at the {ord} {sig1}",
        "[k1] {turnv} {side} at the {sig1} after the next one", "{take} a {side} turn at the {ord} {sig1}",
        "{turnv} {side} at {sig1} number {nc}", "go through the {firstk} {sigk}(,|) then {turnv} {side} at the next",
        "[k1] {take} the {side} at the second {sig1}, not the first", "drive to the {ord} {sig1} and {turnv} {side}",
        "{straight} through {kc} {sigk} and {turnv} {side} at the {next} one",
        "at the {ord} {sig1} you (need to|should) {turnv} {side}",
        "[k1] go through the first {sig1} and {turnv} {side} at the second (one|)",
        "[k1] don't turn at the first {sig1}(,|) {turnv} {side} at the second (one|)",
        "[k2+] pass the {firstk} {sigk} and {turnv} {side} at the {ord}",
        "[k2+] carry on past {kc} {sigk} and {turnv} {side} at the {ord} (one|)",
    ],
    # go straight through c junctions: c x N? (side from context unless named)
    "straight": [
        "[c1] {straight} at the {next} {junc1}", "[c1] {straight} through the {next} {junc1}",
        "[c1] {straight} across the {junc1}", "[c1] {straight} past the {next} {junc1}",
        "[c1] keep moving straight on the {junc1}", "[c1] cross the {next} {junc1}", "[c1] go through the {next} {junc1}",
        "[c1] don't turn at the {next} {junc1}", "[c1] ignore the {next} {junc1}", "[c2+] {straight} through the next {kc} {juncs}",
        "{straight} through {kc} {junck}", "cross {kc} {junck}", "{straight} for {kc} {junck}", "drive past {kc} {junck}",
        "[c2+] {skipv} the next {kc} {juncs}", "[c1] {skipv} the {next} {junc1}", "[c2+] {straight} at the first {kc} {juncs}",
        "stay on this road through {kc} {junck}", "[c2] {straight} at the {junc1}, and again at the one after",
        "[c1] at the {next} {junc1}(,|) {straight}", "[c1] {straight} over the {junc1}", "[c1] pass the {next} {junc1}",
        "[c2+] go through the next {kc} {juncs} without turning", "[c1] {straight} when you reach the {junc1}",
        "[c1] don't turn, just {straight} at the {junc1}", "[c2+] {straight} at the next {kc} {juncs}",
        "[c1] continue straight on at the {junc1}", "[c1] carry on through the {junc1}",
    ],
    # go straight past c junctions offering a named side: c x N<side>
    "straight_side": [
        "[c1] {skipv} the {next} {side}", "{skipv} the {firstk} {sidek}", "[c2+] {skipv} the next {kc} {sidek}",
        "[c1] don't take the {next} {side}", "[c1] don't turn {side} at the {next} {junc1}",
        "[c1] {straight} past the {next} {side}", "{straight} past {kc} {sidek}", "pass {kc} {sidek}",
        "ignore {kc} {sidek}", "[c1] don't turn {side}, {straight}", "[c1] do not take the {side} (turn|)",
        "[c1] {straight} and don't take the {side}", "[c1] miss the {next} {side} turn", "drive past {kc} {sidek}",
    ],
    # straight through c signals: c x TN?
    "sigstraight": [
        "[c1] {straight} at the {sig1}", "[c1] {straight} through the {next} {sig1}", "[c1] go through the {sig1}",
        "[c1] pass the {sig1}", "[c1] cross the {sig1}", "[c1] drive past the {sig1}", "[c1] don't turn at the {sig1}",
        "[c1] ignore the {sig1}", "[c1] at the {sig1}(,|) {straight}", "[c1] at the {sig1} go straight on",
        "[c1] {straight} when you reach the {sig1}", "go through {kc} {sigk}", "pass {kc} {sigk}",
        "[c2+] {straight} through the next {kc} {sigs}", "[c2+] {straight} at the first {kc} {sigs}",
        "[c2+] {skipv} the next {kc} {sigs}", "{straight} past {kc} {sigk}", "[c1] {straight} across the {sig1}",
        "[c1] at the {next} {sig1} don't turn", "[c2+] drive through {kc} {sigs} without turning",
        "[c1] keep going through the {sig1}", "[c1] continue past the {sig1}",
    ],
    # straight at c signals offering a named side: c x TN<side>
    "sigstraight_side": [
        "[c1] don't turn {side} at the {sig1}", "[c1] don't take the {side} at the {sig1}",
        "[c1] {skipv} the {side} at the {sig1}", "[c1] at the {sig1}(,|) don't turn {side}, {straight}",
        "{skipv} the {side} at the {firstk} {sigk}", "[c1] {straight} at the {sig1}, not {side}",
    ],
    # the whole instruction is "go straight": NL (convention 5)
    "bare_straight": ["go straight", "keep going straight", "just keep going straight", "straight ahead",
                      "go straight on", "continue straight", "keep straight", "drive straight", "go straight ahead",
                      "carry straight on", "stay straight", "just go straight", "continue straight ahead"],
}

# a straight-through step followed by a first turn, said as one phrase ("turn left after the lights"):
# tokens TN? ? (signal) or N? ? (junction)
PAIR_FAMILIES: dict[str, list[str]] = {
    "after_sig": ["{turnv} {side} after the {sig1}", "after the {sig1}(,|) {take} the (next|first) {side}",
                  "{take} the first {side} after the {sig1}", "once you pass the {sig1}(,|) {turnv} {side}",
                  "{take} {det} {side} (right|just) after the {sig1}", "go through the {sig1} and then {turnv} {side}",
                  "{turnv} {side} once you're past the {sig1}", "past the {sig1}(,|) {turnv} {side}"],
    "after_junc": ["{take} the first {side} after the {junc1}", "after the {junc1}(,|) {take} the (next|first) {side}",
                   "{turnv} {side} after the {junc1}", "once you cross the {junc1}(,|) {turnv} {side}",
                   "{take} the next {side} after you cross the {junc1}", "{turnv} {side} just past the {junc1}"],
}

# forms without a verb, used after "followed by" (and sometimes after "then")
NP_FAMILIES: dict[str, list[str]] = {
    "turn1": ["{det} {side}{atj1}", "the first {side}{atj}", "{det} {side} turn{atj1}", "the next {side}",
              "a {side} at the {next} {junc1}", "a {side} in the next {junc1}", "the first {road} on the {side}",
              "another {side}", "{side}", "{side} again", "a {side} at the end of the road", "a quick {side}",
              "a {side} right after", "an immediate {side}", "the first on the {side}",
              "a {side} onto {street_name}", "a {side} at the {landmark}"],
    "turnn": ["the {ord} {side}{atj}", "the {ord} {side} turn", "the {ord} {road} on the {side}",
              "a {side} at the {ord} {junc1}", "{ord} {side}", "the {ord} {side} after that",
              "a {side} at the {ord} {road}", "the {ord} {road} on your {side}", "the {ord} on the {side}",
              "the {ord} one on the {side}"],
    "sig1": ["a {side} at the {sig1}", "{side} at the {sig1}", "the {side} at the {next} {sig1}",
             "a {side} turn at the {sig1}", "another {side} at the {sig1}", "a {side} at the {next} {sig1}"],
    "sign": ["a {side} at the {ord} {sig1}", "the {ord} {side} at the {sig1}", "{side} at the {ord} {sig1}",
             "a {side} turn at the {ord} {sig1}"],
}

ATJ = ["", "", "", "", " at the {junc1}", " at the intersection", " at the crossroad", " at the {junc1}"]
ATJ1 = ATJ + [" at the {next} {junc1}", " in the next {junc1}", " when you reach the {junc1}", " at the {junc1} ahead"]

CONNECT_VP = [", then ", " then ", " and then ", ", and then ", " and ", ", and ", ". Then ", ". After that, ",
              ", after that ", " and after that ", ". Next, ", ", next ", "; then ", ". ", ", ", " after which ",
              " and afterwards ", ". Afterwards, ", " and once you've done that, ", ". Once that's done, ",
              ", then immediately ", ". From there, ", " and from there ", ", after which you ", " then you ",
              ". Then you have to ", ". After this ", " and later ", ", afterwards ", " & then ", " post that, ",
              ", post that ", " and after this ", ". Now ", ", and next ", " then u ", ". And then ", " - then ",
              ", after that you ", " and immediately "]
CONNECT_LAST = [". Finally, ", ", and finally ", " and lastly ", ". Lastly, ", " and at last "]
CONNECT_NP = [" followed by ", ", followed by ", " and then ", ", then ", " then ", " and after that ",
              ". Then ", " and then ", " followed by "]

NULL_TEXT = [
    "what's the weather like today", "play some music", "hello", "how far is it", "i'm hungry",
    "tell me a joke", "turn on the radio", "open the window", "how are you doing", "is this the right car",
    "thanks", "please", "ok", "stop", "wait here", "drive", "go", "let's go", "take me home",
    "take me to the station", "your destination is on the {side}", "follow the road",
    "continue until the end of the road", "keep driving", "the shop is on the {side}", "park on the {side}",
    "it's on your {side}", "drive carefully please", "slow down", "honk the horn", "lock the doors",
    "go to the airport", "can you hear me", "turn up the volume", "i left my phone", "you're right",
    "that's right", "all right", "right now", "left over", "what is left", "we left early",
    "turn the lights on", "the light is green", "stop at the red light", "wait at the signal",
    "is there a junction nearby", "how many intersections are there", "the crossing is busy",
    "follow the road until the {junc1}", "go to the end of the road", "drive until the road ends",
    "thank you very much", "never mind", "cancel", "pull over here",
]


@dataclass(frozen=True)
class Example:
    text: str
    tokens: tuple[str, ...]
    split: str
    templates: tuple[str, ...] = field(default=(), compare=False)


@dataclass
class Corpus:
    config: CorpusConfig
    splits: dict[str, list[Example]]

    def __getitem__(self, name: str) -> list[Example]:
        return self.splits[name]

    def fingerprint(self) -> str:
        """sha256 of every split's texts and gold tokens, in order: training records it in the checkpoint's
        config.json, and the evaluation checks that the corpus it regenerates from the config is that one
        (``corpus_text`` keeps the generator's text handling frozen so that it stays so)."""
        import hashlib

        h = hashlib.sha256()
        for name in sorted(self.splits):
            h.update(f"\x00{name}\x00".encode())
            for e in self.splits[name]:
                h.update(f"{e.text}\x01{' '.join(e.tokens)}\x02".encode())
        return h.hexdigest()


# --------------------------------------------------------------------------------------------------

_SLOT = re.compile(r"\{(\w+)\}")
_ALT = re.compile(r"\(([^()]*)\)")
_TAG = re.compile(r"^\[(k1|k2\+|c1|c2\+|c2)\]\s*")


def _tag_ok(tag: str | None, k: int) -> bool:
    if tag is None:
        return True
    want = int(tag[1])
    return k == want if not tag.endswith("+") else k >= want


def split_templates(templates: list[str], every: int) -> tuple[list[str], list[str]]:
    """(train, held-out): every ``every``-th template (offset 2) is held out."""
    train = [t for i, t in enumerate(templates) if i % every != 2 % every]
    held = [t for i, t in enumerate(templates) if i % every == 2 % every]
    return train, held


class _Realiser:
    def __init__(self, rng: random.Random, every: int):
        self.rng = rng
        self.every = every

    def choice(self, items: list[str], held: bool | None) -> str:
        """held: True -> held-out part only; False -> training part only; None -> any."""
        if held is None:
            return self.rng.choice(items)
        tr, ho = split_templates(items, self.every)
        return self.rng.choice(ho if held else tr)

    def fill(self, text: str, ctx: dict, held: bool | None) -> str:
        # alternations first (innermost), then slots, recursively
        for _ in range(10):
            m = _ALT.search(text)
            if not m:
                break
            text = text[: m.start()] + self.rng.choice(m.group(1).split("|")) + text[m.end() :]
        return _SLOT.sub(lambda m: self.fill(self.slot(m.group(1), ctx, held), ctx, held), text)

    def slot(self, name: str, ctx: dict, held: bool | None) -> str:
        r = self.rng
        side = ctx.get("side")
        n = ctx.get("n", 1)
        k = ctx.get("k", 1)
        if name == "side":
            return SIDE_WORD[side]
        if name == "sidek":
            w = SIDE_WORD[side]
            if k == 1:
                return r.choice([w, w, f"{w} turn"])
            return r.choice([f"{w}s", f"{w}s", f"{w} turns", f"turns on the {w}", f"{w} hand turns"])
        if name == "ord":
            if n == 1:
                return r.choice(["first", "1st", "next"])
            return ORD_NUM[n - 1] if r.random() < 0.25 else ORD[n - 1]
        if name in ("kc", "nc"):
            v = k if name == "kc" else n
            if v == 2 and name == "kc" and r.random() < 0.08:  # "a couple of lefts", never "number a couple of"
                return "a couple of"
            return str(v) if r.random() < 0.25 else COUNT[v - 1]
        if name == "firstk":
            return "first" if k == 1 else f"first {str(k) if r.random() < 0.25 else COUNT[k - 1]}"
        if name == "junck":
            return r.choice(LEX["junc1"] if k == 1 else LEX["juncs"])
        if name == "sigk":
            return r.choice(LEX["sig1"] if k == 1 else LEX["sigs"])
        if name == "atj":
            return r.choice(ATJ)
        if name == "atj1":
            return r.choice(ATJ1)
        if name in ("travel", "travel_junc", "travel_end", "polite", "suffix"):
            return self.choice(LEX[name], held)
        if name in LEX:
            return r.choice(LEX[name])
        return self.construction_slot(name, ctx)

    def construction_slot(self, name: str, ctx: dict) -> str:
        """The slots of :mod:`kitti_lang.language.constructions`."""
        r = self.rng
        k, n = ctx.get("k", 1), ctx.get("n", 1)
        if name == "rc":
            return str(k) if r.random() < 0.2 else COUNT[k - 1]
        if name == "passlist":
            return pass_list(SIDE_WORD[ctx["side"]], n, r.choice)
        if name == "passlistj":
            return pass_list_junc(n, r.choice(LEX["junc1"]), r.choice(LEX["juncs"]), r.choice)
        if name == "placek":
            return r.choice(LEX["sig1"] if ctx.get("signal") else LEX["junc1"])
        if name == "placesk":
            return self.slot("sigk" if ctx.get("signal") else "junck", ctx, None)
        if name == "passv":
            return r.choice(PASS_VERBS)
        if name == "passvj":
            return r.choice(PASS_VERBS_JUNC)
        raise KeyError(f"template slot {{{name}}} has no filler")


PLAN_STEPS_WEIGHTS = (30, 34, 18, 9, 4, 2, 2, 1)  # how often a plan has 1, 2, .. 8 decisions (before repeats)
#: "medium" plans: 3 to 5 decisions 60 % of the time: long plans are where a model slips
LONG_PLAN_STEPS_WEIGHTS = (16, 24, 32, 20, 8)
#: long plans (the ``long`` split and part of the training data) have this many tokens
LONG_PLAN_TOKENS = (10, 15)
REPEAT_RATE = 0.12  # chance that a first turn is said (and done) again 1-3 more times: "turn left twice"
#: "clause" plans: what one clause of a longer instruction says (see :mod:`kitti_lang.language.clauses`):
#: one decision, sometimes two (a straight-through and the turn after it, a repetition)
CLAUSE_PLAN_STEPS_WEIGHTS = (82, 18)
PlanKind = Literal["main", "medium", "long", "clause"]


def _sample_step(r: random.Random, turn_weights=(48, 27, 15, 7, 3)) -> Step:
    side = r.choice(["L", "R"])
    signal = r.random() < 0.3
    if r.random() < 0.78:
        n = r.choices([1, 2, 3, 4, 5], weights=turn_weights)[0]
        return Step("turn", side, n - 1, signal)
    c = r.choices([1, 2, 3], weights=[62, 28, 10])[0]
    return Step("straight", side if r.random() < 0.3 else None, c, signal)


def _fix_plan(steps: list[Step]) -> list[Step]:
    """"skip the first left, then take the second left" would clash with convention 3 (absolute
    ordinals after a skip of the same side): after a named-side skip, a same-side turn is the next one.
    Likewise "go through the first junction, then turn left at the second" counts from the start, while
    "... then take the second left" may be read either way: after any straight step, a turn of the same
    kind (signal or not) is the next one; the absolute readings are single templates of "turnn"/"sign"."""
    steps = list(steps)
    for i in range(1, len(steps)):
        a, b = steps[i - 1], steps[i]
        if a.kind == "straight" and b.kind == "turn" and a.side in (None, b.side) and b.signal == a.signal \
                and b.skips > 0:
            steps[i] = Step("turn", b.side, 0, b.signal)
    return steps


def _with_repeats(r: random.Random, steps: list[Step]) -> list[Step]:
    out: list[Step] = []
    for st in steps:
        out.append(st)
        if st.kind == "turn" and st.skips == 0 and r.random() < REPEAT_RATE:
            out += [st] * r.choices([1, 2, 3], weights=[70, 22, 8])[0]
    return out


def _sample_plan(r: random.Random, kind: PlanKind = "main") -> list[Step]:
    if kind == "long":
        return _sample_long_plan(r)
    weights = {"main": PLAN_STEPS_WEIGHTS, "medium": LONG_PLAN_STEPS_WEIGHTS, "clause": CLAUSE_PLAN_STEPS_WEIGHTS}[kind]
    m = r.choices(range(1, len(weights) + 1), weights=weights)[0]
    return _fix_plan(_with_repeats(r, [_sample_step(r) for _ in range(m)]))


def _sample_long_plan(r: random.Random) -> list[Step]:
    """A plan of LONG_PLAN_TOKENS tokens: mostly first turns, as people chain them ("left, then right, ...")."""
    lo, hi = LONG_PLAN_TOKENS
    want = r.randint(lo, hi)
    for _ in range(100):
        steps: list[Step] = []
        while len(steps_to_tokens(steps)) < want:
            steps.append(_sample_step(r, turn_weights=(70, 20, 7, 3, 0)))
        steps = _fix_plan(_with_repeats(r, steps))
        if lo <= len(steps_to_tokens(steps)) <= hi:
            return steps
    raise RuntimeError("cannot draw a long plan")  # not reached: 100 draws always find one


def _plant_held_construction(r: random.Random, plan: list[Step]) -> tuple[list[Step], int, str] | None:
    """Put a decision that a held-out construction can say into ``plan``: (plan, index, construction)."""
    name = r.choice(sorted(HELDOUT_CONSTRUCTIONS))
    j = r.randrange(len(plan))
    side = r.choice(["L", "R"])
    if name == "repeat_signal":
        new = [Step("turn", side, 0, True)] * r.choices([2, 3, 4], weights=[60, 30, 10])[0]
    elif name == "side_number":
        new = [Step("turn", side, r.choices([1, 2, 3, 4], weights=[40, 35, 15, 10])[0], False)]
    else:
        new = [Step("turn", side, r.choice([2, 3]), False)]
    plan = _fix_plan(plan[:j] + new + plan[j + 1 :])
    ok = [i for i in range(len(plan)) if any(c.name == name for c, _ in applicable(plan, i, True))]
    return (plan, ok[0], name) if ok else None


def _family(st: Step) -> tuple[str, int, int]:
    """(family, n, k) of a step."""
    if st.kind == "turn":
        n = st.skips + 1
        return ("sig1" if n == 1 else "sign") if st.signal else ("turn1" if n == 1 else "turnn"), n, max(n - 1, 1)
    fam = "sigstraight" if st.signal else "straight"
    if st.side is not None:
        fam += "_side"
    return fam, st.skips, st.skips


def _pick_template(re_: _Realiser, templates: list[str], k: int, held: bool | None) -> str:
    pool = templates
    if held is not None:
        tr, ho = split_templates(templates, re_.every)
        pool = ho if held else tr
    ok = [t for t in pool if _tag_ok((_TAG.match(t).group(1) if _TAG.match(t) else None), k)]
    if not ok:  # no template of the wanted part fits this count: the caller draws another plan
        raise _NoTemplate
    return re_.rng.choice(ok)


class _NoTemplate(Exception):
    pass


def _typo(word: str, r: random.Random) -> str:
    i = r.randrange(len(word) - 1)
    op = r.randrange(4)
    if op == 0:  # swap
        return word[:i] + word[i + 1] + word[i] + word[i + 2 :]
    if op == 1:  # drop
        return word[:i] + word[i + 1 :]
    if op == 2:  # double
        return word[:i] + word[i] + word[i:]
    return word[:i] + r.choice("abcdefghijklmnopqrstuvwxyz") + word[i + 1 :]


_LEX_FIXER = None


def _recoverable(typo: str, word: str) -> bool:
    global _LEX_FIXER
    if _LEX_FIXER is None:
        from kitti_lang.language.corpus_text import COMMON_WORDS, SpellFixer

        _LEX_FIXER = SpellFixer({w: 10 for w in lexicon_words() if w.isalpha()}, known=COMMON_WORDS)
    t = typo.lower()
    if t in _LEX_FIXER.known:
        return False  # a real word: "left" -> "let"
    return _LEX_FIXER.fix(t) == word


def _surface(text: str, r: random.Random, typo_rate: float) -> str:
    """Spaces, typos, capitals and final punctuation."""
    text = re.sub(r"\s+", " ", text).strip()
    text = re.sub(r"\s+([,.;])", r"\1", text)
    text = re.sub(r"([,.;])\1+", r"\1", text)
    if r.random() < 0.06:  # telegraphic style: "take second right and then third left"
        text = re.sub(r"\b(the|a) (?=(first|second|third|fourth|fifth|next|left|right|1st|2nd|3rd|4th|5th)\b)", "", text)
    if typo_rate > 0:
        words = text.split(" ")
        for i, w in enumerate(words):
            core = w.strip(",.;")
            if len(core) >= 4 and core.isalpha() and r.random() < typo_rate:
                bad = _typo(core, r)
                # only typos a reader (and the spelling repair) can still undo: "rigth", not "let" for "left"
                if _recoverable(bad, core.lower()):
                    words[i] = w.replace(core, bad)
        text = " ".join(words)
    u = r.random()
    if u < 0.62:  # sentence case
        text = re.sub(r"(^|[.!?]\s+)([a-z])", lambda m: m.group(1) + m.group(2).upper(), text)
        text = re.sub(r"\bi\b", "I", text)
    elif u < 0.66:
        text = text.title()
    elif u < 0.69:
        text = text.upper()
    p = r.random()
    if p < 0.55:
        text += "."
    elif p < 0.6:
        text += "!"
    if r.random() < 0.05:
        text = text.replace(",", "")
    return text


DISCOURSE = ["um", "uh", "erm", "like", "you know", "I mean", "basically", "so", "okay", "hmm", "yeah"]
CONSTRUCTION_RATE = 0.35  # chance that a decision some construction can say is said with one


@dataclass
class _Plan:
    """What :func:`realise` needs besides the plan: which step must use held-out material."""

    held_step: int | None = None  # index of the step that must use a held-out template
    held_cx: str | None = None  # ... or this held-out construction (at held_step)
    allow_held: bool = False  # other parts may use held-out material (the held-out template split)


def _connector(re_: _Realiser, i: int, n_steps: int, np_ok: bool, base: bool | None) -> tuple[str, bool]:
    """The words joining decision i to the previous one, and whether the next phrase is a noun phrase."""
    r = re_.rng
    if np_ok and r.random() < 0.3:
        conn, np_form = re_.choice(CONNECT_NP, base), True
    elif i == n_steps - 1 and n_steps > 2 and r.random() < 0.3:
        conn, np_form = re_.choice(CONNECT_LAST, base), False
    else:
        conn, np_form = re_.choice(CONNECT_VP, base), False
    if r.random() < 0.06:  # discourse filler: ", then um, turn left"
        conn = conn.rstrip() + " " + r.choice(DISCOURSE) + (", " if r.random() < 0.5 else " ")
    return conn, np_form


def _construction_phrase(re_: _Realiser, plan: list[Step], i: int, spec: _Plan, base: bool | None):
    """(phrase, template id, steps covered) when step i is said with a construction, else None."""
    r = re_.rng
    if spec.held_cx is not None and spec.held_step == i:
        options = [(c, k) for c, k in applicable(plan, i, True) if c.name == spec.held_cx]
    elif spec.held_step == i or r.random() >= CONSTRUCTION_RATE:
        return None
    else:
        options = applicable(plan, i, False)  # held-out constructions only where spec.held_cx says
        if spec.held_step is not None:  # never swallow the step that must use a held-out template
            options = [(c, k) for c, k in options if not i < spec.held_step < i + k]
    if not options:
        return None
    c, covered = r.choice(options)
    st = plan[i]
    if c.name.startswith("repeat"):
        k = covered  # how many times the turn is made
    elif st.kind == "straight":
        k = st.skips  # how many junctions are passed
    else:
        k = max(st.skips, 1)
    ctx = {"side": st.side, "n": st.skips + 1, "k": k, "signal": st.signal}
    ok = [t for t in c.templates if _tag_ok((_TAG.match(t).group(1) if _TAG.match(t) else None), k)]
    if not ok:
        return None
    t = r.choice(ok)
    return re_.fill(_TAG.sub("", t), ctx, base), f"cx/{c.name}#{t}", covered


def realise(plan: list[Step], r: random.Random, every: int, held_step: int | None = None,
            allow_held: bool = False, held_cx: str | None = None) -> tuple[str, tuple[str, ...]]:
    """Phrase a plan. ``held_step``: index of the step that must use a held-out template (or, with
    ``held_cx``, that held-out construction); ``allow_held``: whether other parts may use held-out
    templates (False for train/val/test). Held-out constructions are used only where ``held_cx`` says."""
    spec = _Plan(held_step, held_cx, allow_held)
    re_ = _Realiser(r, every)
    base = None if allow_held else False
    parts: list[str] = []
    used: list[str] = []
    bare = len(plan) == 1 and plan[0].kind == "straight" and plan[0].side is None and plan[0].skips == 1 \
        and not plan[0].signal and r.random() < 0.08
    i = 0
    while i < len(plan):
        st = plan[i]
        fam, n, k = _family(st)
        held = True if held_step == i and held_cx is None else base
        nxt = plan[i + 1] if i + 1 < len(plan) else None
        if (fam in ("straight", "sigstraight") and k == 1 and nxt is not None and nxt.kind == "turn"
                and nxt.skips == 0 and not nxt.signal and held_step not in (i, i + 1) and r.random() < 0.2):
            # "turn left after the lights": this step and the next one in one phrase
            if i > 0:
                parts.append(re_.choice(CONNECT_VP, base))
            pair = "after_sig" if st.signal else "after_junc"
            t = _pick_template(re_, PAIR_FAMILIES[pair], 1, held)
            used.append(f"pair/{pair}#{t}")
            parts.append(re_.fill(t, {"side": nxt.side, "n": 1, "k": 1}, held))
            i += 2
            continue
        cx = None if bare else _construction_phrase(re_, plan, i, spec, base)
        np_form = False
        if i > 0:
            conn, np_form = _connector(re_, i, len(plan), fam in NP_FAMILIES and cx is None, base)
            parts.append(conn)
        if cx is not None:
            body, tid, covered = cx
            used.append(tid)
            parts.append(body)
            i += covered
            continue
        parts.append(_step_phrase(re_, st, "bare_straight" if bare else fam, n, k, np_form, held, base, used))
        i += 1
    return _frame(re_, "".join(parts), base), tuple(used)


def _step_phrase(re_: _Realiser, st: Step, fam: str, n: int, k: int, np_form: bool, held, base, used: list) -> str:
    """One decision with a template of its family (a verb phrase, or a noun phrase after "followed by")."""
    r = re_.rng
    ctx = {"side": st.side, "n": n, "k": k}
    tmpls = NP_FAMILIES[fam] if np_form else FAMILIES[fam]
    t = _pick_template(re_, tmpls, k, held)
    used.append(f"{'np' if np_form else 'vp'}/{fam}#{t}")
    body = re_.fill(_TAG.sub("", t), ctx, held)
    if not np_form and st.kind == "turn" and not st.signal and r.random() < 0.1:
        body = re_.fill("{travel}", ctx, base) + r.choice([" and ", ", then ", " then ", ", "]) + body
    if not np_form and r.random() < 0.05:
        mid = r.choice(LEX["mid"])
        body = body + (" " + mid if mid else "")
    return body


def _frame(re_: _Realiser, text: str, base: bool | None) -> str:
    """Politeness or a discourse word before, arrival filler after."""
    r = re_.rng
    if r.random() < 0.3 and not re.match(r"^(left|right)\b", text):
        text = re_.fill("{polite}", {}, base) + " " + text
    elif r.random() < 0.04:
        text = r.choice(DISCOURSE) + (", " if r.random() < 0.6 else " ") + text
    if r.random() < 0.2:
        side = r.choice(["L", "R"])
        text = text + r.choice([", ", " ", ". ", " and "]) + re_.fill("{suffix}", {"side": side}, base)
    return text


def _null_example(r: random.Random, typo_rate: float) -> str:
    u = r.random()
    if u < 0.25:  # gibberish
        words = ["".join(r.choice("abcdefghijklmnopqrstuvwxyz") for _ in range(r.randint(2, 9)))
                 for _ in range(r.randint(1, 6))]
        return " ".join(words)
    if u < 0.3:
        return r.choice(["", ".", "...", "?", "!!", "-", "123", "42"])
    re_ = _Realiser(r, 5)
    text = re_.fill(r.choice(NULL_TEXT), {"side": r.choice(["L", "R"])}, None)
    if r.random() < 0.3:
        text = re_.fill("{polite}", {}, None) + " " + text
    return _surface(text, r, typo_rate)


def _key(text: str) -> str:
    return " ".join(w for w in split_words(text) if w.isalpha() or w.startswith("<"))


Mode = Literal["plain", "heldout_templates", "heldout_constructions"]


def _draw(r: random.Random, cfg: CorpusConfig, mode: Mode, kinds: dict[str, float]):
    """One (plan, realisation) or None (no template fits; draw again). ``kinds``: share of plans of
    each :data:`PlanKind` other than "main"."""
    u, kind = r.random(), "main"
    for k, share in kinds.items():
        if u < share:
            kind = k
            break
        u -= share
    plan = _sample_plan(r, kind)  # type: ignore[arg-type]
    held_step, held_cx = None, None
    if mode == "heldout_constructions":
        planted = _plant_held_construction(r, plan)
        if planted is None:
            return None
        plan, held_step, held_cx = planted
    elif mode == "heldout_templates":
        held_step = r.randrange(len(plan))
    toks = steps_to_tokens(plan)
    if not 1 <= len(toks) <= MAX_ENCODING_LEN:
        return None
    try:
        text, used = realise(plan, r, cfg.heldout_every, held_step, mode == "heldout_templates", held_cx)
    except _NoTemplate:
        return None
    if held_cx is not None and not any(u.startswith(f"cx/{held_cx}#") for u in used):
        return None
    return toks, _surface(text, r, cfg.typo_rate), used


def _make(r: random.Random, cfg: CorpusConfig, n: int, split: str, mode: Mode, seen: set[str],
          kinds: dict[str, float] | None = None) -> list[Example]:
    """n examples with texts unique against (and added to) ``seen``. ``mode``: "heldout_templates":
    one step per instruction uses a held-out template; "heldout_constructions": one uses a held-out
    construction; "plain": neither. ``kinds``: the share of plans drawn "medium" or "long" (see
    :func:`_sample_plan`; the rest "main")."""
    out: list[Example] = []
    tries = 0
    while len(out) < n:
        tries += 1
        if tries > 50 * n + 1000:
            raise RuntimeError(f"corpus generator cannot find {n} unique {split} instructions")
        got = _draw(r, cfg, mode, kinds or {})
        if got is None:
            continue
        toks, text, used = got
        if len(text.split()) > cfg.max_words:
            continue
        key = _key(text)
        if key in seen:
            continue
        seen.add(key)
        out.append(Example(text, toks, split, used))
    return out


#: the evaluated splits besides train / val / test, and the corpus config field giving each one's size
EXTRA_SPLITS = {"heldout": "n_heldout", "heldout_constructions": "n_heldout_constructions", "long": "n_long"}


def generate(config: CorpusConfig | None = None) -> Corpus:
    """Generate all splits. Same config (seed included) -> identical corpus.

    Texts are unique across all splits after normalisation (lower-case, no punctuation), so no test
    instruction is a re-cased copy of a training one."""
    cfg = config or CorpusConfig()
    r = random.Random(cfg.seed)
    seen = handwritten_keys()  # no generated text equals a hand-written evaluation one
    main = _make(r, cfg, cfg.n_train + cfg.n_val + cfg.n_test, "main", "plain", seen, {"long": cfg.main_long_share})
    r.shuffle(main)
    a, b = cfg.n_train, cfg.n_train + cfg.n_val
    splits = {
        "train": [Example(e.text, e.tokens, "train", e.templates) for e in main[:a]],
        "val": [Example(e.text, e.tokens, "val", e.templates) for e in main[a:b]],
        "test": [Example(e.text, e.tokens, "test", e.templates) for e in main[b:]],
        "heldout": _make(r, cfg, cfg.n_heldout, "heldout", "heldout_templates", seen),
    }
    nulls = [Example(_null_example(r, cfg.typo_rate), (), "null") for _ in range(cfg.n_null_train + cfg.n_null_eval)]
    hand = handwritten_keys()
    splits["null_train"] = [Example(e.text, (), "null_train") for e in nulls[: cfg.n_null_train] if _key(e.text) not in hand]
    splits["null_eval"] = [Example(e.text, (), "null_eval") for e in nulls[cfg.n_null_train :]]
    # drawn after the original splits, from their own streams
    rc = random.Random(f"{cfg.seed}/heldout_constructions")
    splits["heldout_constructions"] = _make(rc, cfg, cfg.n_heldout_constructions, "heldout_constructions",
                                            "heldout_constructions", seen)
    splits["long"] = _make(random.Random(f"{cfg.seed}/long"), cfg, cfg.n_long, "long", "plain", seen, {"long": 1.0})
    return Corpus(cfg, splits)


def fresh_training_examples(corpus: Corpus, n: int, round_: int, long_share: float = 0.0,
                            long_plan_share: float = 0.0, clause_share: float = 0.0) -> list[Example]:
    """``n`` new training instructions for training round ``round_`` (>= 1): drawn like the train split
    (training templates and constructions only; ``long_share`` of the plans "medium", with 3-5
    decisions more often, ``long_plan_share`` "long", with 10-15 tokens, and ``clause_share``
    "clause", one decision or two, as one clause of a longer instruction says them) from their own
    seeded stream, and never equal (after normalisation) to a text of any evaluated split of
    ``corpus``, so val / test / held-out / long stay unseen. Same corpus, round and shares -> same
    examples (with ``clause_share`` 0, the same as before that share existed)."""
    if long_share + long_plan_share + clause_share > 1 + 1e-9:
        raise ValueError("the shares of medium, long and clause plans add up to more than 1")
    cfg = corpus.config
    r = random.Random(f"{cfg.seed}/fresh/{round_}")
    seen = {_key(e.text) for split in ("val", "test", "null_eval", *EXTRA_SPLITS) for e in corpus[split]}
    seen |= handwritten_keys()
    kinds = {"medium": long_share, "long": long_plan_share}
    if clause_share > 0:
        kinds["clause"] = clause_share
    return _make(r, cfg, n, "train", "plain", seen, kinds)


def handwritten_keys() -> set[str]:
    """Normalised texts of every hand-written evaluation instruction (the paper's examples, hand-written
    v1 and v2 with their no-behaviour lists): the generator never writes one of them, so training never
    reads them."""
    from kitti_lang.language.handwritten import HANDWRITTEN_V2, HANDWRITTEN_V2_NO_BEHAVIOUR
    from kitti_lang.language.people import NO_BEHAVIOUR, PAPER_EXAMPLES, PEOPLE_DEV

    texts = [t for t, _ in HANDWRITTEN_V2 + PEOPLE_DEV + PAPER_EXAMPLES] + list(HANDWRITTEN_V2_NO_BEHAVIOUR + NO_BEHAVIOUR)
    return {_key(t) for t in texts}


def heldout_templates(every: int = 5) -> set[str]:
    """Ids ("vp/turnn#<template>") of all step templates the training splits never use."""
    out: set[str] = set()
    for kind, fams in (("vp", FAMILIES), ("np", NP_FAMILIES), ("pair", PAIR_FAMILIES)):
        for name, ts in fams.items():
            out |= {f"{kind}/{name}#{t}" for t in split_templates(ts, every)[1]}
    return out


def lexicon_words() -> set[str]:
    """Every word the generator can write (before typos), for spelling repair."""
    texts: list[str] = []
    for fams in (FAMILIES, NP_FAMILIES, PAIR_FAMILIES):
        for ts in fams.values():
            texts += ts
    for v in LEX.values():
        texts += v
    texts += ATJ1 + CONNECT_VP + CONNECT_LAST + CONNECT_NP + NULL_TEXT + ORD + ORD_NUM + COUNT + ["left", "right"]
    texts += [t for c in CONSTRUCTIONS for t in c.templates] + PASS_VERBS + PASS_VERBS_JUNC + DISCOURSE
    words: set[str] = set()
    for t in texts:
        t = re.sub(r"\{\w+\}|\[[^\]]*\]", " ", t).replace("(", " ").replace(")", " ").replace("|", " ")
        words |= set(split_words(t))
    return words
