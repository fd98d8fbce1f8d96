"""Instruction text -> normalised word list, shared by the rule parser and the model.

Steps: lower-case, split words and punctuation, canonicalise numerals ("2nd" -> "second", "3" ->
"three", "1.2" and other numbers -> "<num>", "onto 5th street" -> a name), expand a few spelling variants
("dont" -> "don't") and abbreviations (a lone L / R is the side, "@" is "at"), and, when a vocabulary is
given, map an unknown word to the closest known word within a small edit distance (typos such as "rigth",
"secnod", "intersecton"); what stays unknown becomes ``<unk>``.

Also here, because the rule parser and the model read them alike: the readings :func:`split_words` applies (places
named first, "after next", run-on turns, landmarks passed, abbreviations of written directions, ...), "it's the
second right" as a turn (:func:`its_direction`), and spelled-out distances (:func:`spelled_numbers`). The spoken
repairs (corrections, confirmations, question tags) are :mod:`kitti_lang.language.repairs`.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping

UNK = "<unk>"
NUM = "<num>"

_WORD_RE = re.compile(r"[a-z]+(?:'[a-z]+)?|\d+(?:[.,]\d+)?(?:st|nd|rd|th)?|[.,;:!?]")  # "1.2 km": one number

ORDINAL_WORDS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth")
COUNT_WORDS = ("one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")
_ORDINAL_SET = frozenset(ORDINAL_WORDS)
_NUMERAL = {str(i + 1): w for i, w in enumerate(COUNT_WORDS)}
_NUMERAL_ORD = {f"{i + 1}{s}": w for i, w in enumerate(ORDINAL_WORDS) for s in ("st", "nd", "rd", "th")}
_VARIANTS = {
    "dont": "don't", "donot": "don't", "doesnt": "doesn't", "youll": "you'll", "youre": "you're",
    "its": "it's", "thats": "that's", "lets": "let's", "isnt": "isn't", "ur": "your", "u": "you",
    "thru": "through", "til": "till", "until": "until", "nxt": "next", "rt": "right", "lft": "left",
    "straigt": "straight", "strait": "straight", "stright": "straight", "streight": "straight",
    "centre": "center", "metres": "meters", "metre": "meter", "signalised": "signalized",
    "crossroads": "crossroads", "trafficlight": "traffic light", "trafficlights": "traffic lights",
    "stoplights": "stoplights", "2x": "twice", "rite": "right", "n": "and", "thn": "then",
    "str8": "straight", "xroads": "crossroads", "xroad": "crossroad", "den": "then",
    # the sequence words of a list ("firstly go right, secondly ...") are no ordinals of junctions
    "firstly": ",", "secondly": ",", "thirdly": ",", "fourthly": ",",
    # South African English: a traffic light is a "robot"
    "robot": "traffic light", "robots": "traffic lights",
    "righto": "okay", "rightio": "okay", "rightyo": "okay",
    # what dictation to a phone writes for the words of a route (no route says "write", "threw" or "their")
    "threw": "through", "their": "there", "youve": "you've", "weve": "we've",
    # American spellings and slang: "stoplite", "the lite", "hang a louie" (a left)
    "stoplite": "stoplight", "stoplites": "stoplights", "lite": "light", "lites": "lights", "louie": "left",
    # other languages' words in English directions: "semaphore" (a traffic light), "go direct" (straight on)
    "semaphore": "traffic light", "semaphores": "traffic lights", "semafore": "traffic light",
    "semafores": "traffic lights", "semaforo": "traffic light", "direct": "straight",
    "lt": "left", "traverse": "go through", "thrice": "three times",
    # Scots, Caribbean and other spoken forms: "on yer right", "dinnae take the first left", "tek di third left"
    "yer": "your", "yuh": "your", "ye": "you", "dinnae": "don't", "dinna": "don't", "doh": "don't", "efter": "after",
    "doon": "down", "tae": "to", "di": "the", "tek": "take", "mek": "make", "pon": "on", "lef": "left",
}


# frequent English words that must never be "repaired" into a keyword (when -> then, stop -> shop)
COMMON_WORDS = frozenset("""
a about above across after again against ahead all almost along already also always am an and another any
anything are area around as ask at away back bank be because been before behind being below best better
between big bit block blocks both bridge building bus but by call came can car care center church city
close come coming could court day did do does doing done down drive driving during each east else end
enough even ever every exit far fast feet few find fine first five for forward four from front gas get
give go going gone good got great green half hand has have he her here high highway hill his home hospital
hotel house how i if in into is it its just keep kind know lane last later left less let like line little
long look lot main make mall many market may me mile miles minute minutes more most much must my near
need never new next nice night no north not now number of off office ok on once one only onto open or
other our out over own park parking part pass past people place please point police post pull put quick
quickly ramp red right road roads round school second see set shall she shop should side sight sign
signs since slow small so some soon south speed square station stay still stop store street streets such
sure take tell than thank thanks that the their them then there these they thing think third this those
though three through till time to today too top toward towards town traffic tunnel turn two under until
up us use very wait walk want was water way we well went were west what when where which while white
who why will with within without would yard yards yes yet you your
might mind easiest easier easy suggest tend usually yesterday
""".split())


#: what a matched word becomes when it is not itself: numerals ("2nd", "3") and spelling variants
_REWRITE: dict[str, tuple[str, ...]] = ({w: tuple(v.split()) for w, v in _VARIANTS.items()} | {w: (v,) for w, v in _NUMERAL.items()}
                                        | {w: (v,) for w, v in _NUMERAL_ORD.items()})


#: an L or R standing alone ("2nd L then R @ the lights", "turn r at the 2nd light"): the side, as people
#: abbreviate it in a message (not "r" after "u" / "you", "u r there")
_SIDE_LETTER_RE = re.compile(r"(?<![\w'&])([LRlr])(?![\w'&])")
_NOT_SIDE_LETTER_AFTER = re.compile(r"(?:\bu|\byou|\bwe|\bthey)\s+$", re.I)


def _side_letter(m: re.Match) -> str:
    if m.group(1) == "r" and _NOT_SIDE_LETTER_AFTER.search(m.string[max(0, m.start() - 6) : m.start()]):
        return m.group(1)
    return "left" if m.group(1) in "Ll" else "right"


#: after these, an ordinal before a street noun names the street ("turn left onto 5th street"), not a junction
_NAME_BEFORE = frozenset({"onto", "into", "on", "down", "along", "up", "to", "toward", "towards"})
_STREET_NOUNS = frozenset({"street", "avenue", "ave", "st", "boulevard", "blvd"})
_OBJECT_START = frozenset({"the", "a", "an", "two", "three", "four", "five", "one", "first", "next", "your", "both",
                           "left", "right", "lefts", "rights", "it", "them", "that", "this", "these", "through", "past",
                           "straight", "at", "over", "across", "into", "onto", "off", "down", "up"})
#: past tenses and gerunds of the verbs of a route, where what follows makes them the verb ("we took the second
#: left", "skipping the first two rights"; not "the first turning", "at the crossing")
_VERB_FORMS: dict[str, str] = {
    w: base for base, forms in {
        "skip": ("skipped", "skipping"), "take": ("took", "taking"), "ignore": ("ignored", "ignoring"),
        "miss": ("missed", "missing"), "pass": ("passing",), "turn": ("turned", "turning"), "go": ("went",),
        "cross": ("crossed",), "make": ("made", "making"), "hang": ("hung", "hanging"), "avoid": ("avoided", "avoiding"),
        "leave": ("leaving",), "drive": ("drove",), "bear": ("bore", "bearing"),
    }.items() for w in forms}
_NOUN_BEFORE_GERUND = frozenset({"the", "a", "first", "second", "third", "fourth", "fifth", "next", "this", "that",
                                 "every", "each", "any", "last", "left", "right", "hand", "pedestrian", "zebra",
                                 "without", "not", "no", "of", "than", "stop", "keep"})
#: "at the second semaphore on the left": the place a turn is said at, with its side after it
_PLACE_WORDS_ON = frozenset({"light", "lights", "signal", "signals", "crossing", "crossroad", "crossroads", "junction",
                             "intersection", "corner", "stoplight"})
_VERB_WORDS_ON = frozenset({"turn", "take", "go", "is", "are", "be", "see", "stop", "park", "it's", "destination"})
#: places a number after the noun names ("intersection 2", "signal 3", "junction 1 -> straight")
_NUMBERED_PLACES = frozenset({"intersection", "junction", "crossroad", "crossroads", "crossing", "signal", "light",
                              "lights", "stoplight"})
_AFTER_PLACE_NUMBER = frozenset({":", ",", ".", ";", "-", "turn", "go", "straight", "left", "right", "take", "proceed"})
_JUNCTION_NOUNS = frozenset({"intersection", "intersections", "junction", "junctions", "crossing", "crossings",
                             "crossroad", "crossroads"})
_COMPASS = frozenset({"w", "e", "s", "west", "east", "north", "south"})  # "onto W 4th St": a name


#: hesitations, which say nothing ("take the third right, erm, actually no, the second right")
_FILLERS = frozenset({"erm", "um", "umm", "uh", "er", "uhm", "hmm", "ehm"})
_NOT_RIGHT_BEFORE = frozenset({"it", "this", "that", "down", "these", "them"})
_SENTENCE_OPEN = frozenset({".", "!", "?", ":", ";"})


_OPENERS = frozenset({"oh", "ok", "okay", "well", "so", "now"})
#: the marks that pause a sentence (an item of a list, a clause, a sentence ends at them)
_PAUSES = frozenset({".", ",", ";", ":", "!", "?"})
_SIGNAL_WORDS = frozenset({"light", "lights", "signal", "signals", "stoplight", "stoplights"})


def _spoken_list(words: list[str]) -> list[str]:
    """"here's the plan: one, left at the crossroads; two, right at the lights; three, third left": the numbers of a
    spoken list (one, two, ... in turn, each opening its item and followed by a comma) are pauses."""
    out = list(words)
    want, at = 0, []
    for i, w in enumerate(out):
        if (want < len(COUNT_WORDS) and w == COUNT_WORDS[want] and out[i + 1 : i + 2] == [","]
                and (i == 0 or out[i - 1] in _PAUSES)):
            at.append(i)
            want += 1
    if want < 2:
        return words
    for i in reversed(at):
        del out[i : i + 2]
    return out


_LAST_PLACES = frozenset({"lights", "signals", "junctions", "intersections", "crossroads", "crossings", "corners",
                          "lefts", "rights", "turnings", "turns", "streets", "roads", "sets"})


def _the_last(words: list[str]) -> list[str]:
    """"there are four sets of lights; at the last one, turn left", "count three lefts and take the last one": "the
    last" of places just counted is the one of that number (the fourth, the third)."""
    out = list(words)
    count = None
    for i, w in enumerate(out):
        if w in COUNT_WORDS[1:] and i + 1 < len(out) and out[i + 1] in _LAST_PLACES:
            count = COUNT_WORDS.index(w)
        elif w == "last" and count is not None and i and out[i - 1] == "the" and out[i + 1 : i + 2] != ["of"]:
            out[i] = ORDINAL_WORDS[count]
            count = None
    return out


_GO_TO_VERBS = frozenset({"go", "continue", "drive", "carry", "head", "proceed", "keep"})
_GO_TO_WORDS = frozenset({"on", "to", "up", "as", "far", "going", "driving"})


def _go_to_then_there(words: list[str]) -> list[str]:
    """"continue to the second junction and turn right there", "go on to the next set of lights and turn left": the
    turn at the place gone to ("turn right at the second junction", "turn left at the next set of lights"), which
    convention 3 counts from the start after a skip."""
    out = list(words)
    for i, w in enumerate(out):
        if w not in _GO_TO_VERBS:
            continue
        j = i + 1
        while j < len(out) and out[j] in _GO_TO_WORDS:
            j += 1
        if not (j > i + 1 and out[j : j + 1] == ["the"] and out[j + 1 : j + 2] and out[j + 1] in _ORDINALS_NEXT):
            continue
        k = j + 2
        while k < len(out) and out[k] in _PLACE_FIRST_WORDS:
            k += 1
        if k == j + 2:
            continue
        a = k + (out[k : k + 1] == [","])
        a += out[a : a + 1] == ["and"]
        a += out[a : a + 1] == ["then"]
        e = a
        while e < len(out) and out[e] not in _SENTENCE_ENDS | {","}:
            e += 1
        action = out[a:e]
        there = action[-1:] == ["there"]
        if there:
            action = action[:-1]
        if (len(action) < 2 or not {"left", "right"} & set(action) or not set(action) & _PLACE_FIRST_VERBS
                or len(action) > 4 or set(action) & _PLACE_FIRST_NOT_IN_ACTION | {"post", "so", "like"}):
            continue
        if not there and not _SIGNAL_WORDS & set(out[j:k]):
            continue  # "go to the next junction and turn left" already reads so; a signal gone to needs saying
        out[i:e] = [*action, "at", *out[j:k]]
        break
    return out


_PHRASING_HINTS = frozenset({"but", "behind", "bends", "bend", "curves", "curve", "rather", "instead", "passed", "stop",
                             "round", "around"})
_BEND_VERBS = frozenset({"bends", "curves", "bend", "curve", "swings", "sweeps"})
_PASSED_OPEN = (("once", "you've", "passed"), ("once", "you", "have", "passed"), ("when", "you've", "passed"),
                ("after", "you've", "passed"), ("as", "soon", "as", "you've", "passed"), ("once", "you", "passed"))
_PASSED_OPEN_FIRST = frozenset(o[0] for o in _PASSED_OPEN)


def _more_phrasings(words: list[str]) -> list[str]:
    """More ways of saying a decision: "the next but one street" (the second), "behind the traffic light" (after
    it), "the road bends to the right" (travel: a bend is no junction), "rather than / instead of turning right"
    (without turning right, convention 10), "once you've passed two sets of lights, take ..." (pass them, then
    take)."""
    out = list(words)
    i = 0
    while i < len(out):
        w = out[i]
        if w == "next" and out[i + 1 : i + 3] == ["but", "one"]:
            out[i : i + 3] = ["second"]  # "the next but one street right"
        elif w == "next" and out[i + 1 : i + 2] in (["left"], ["right"]) and out[i + 2 : i + 4] == ["but", "one"]:
            out[i : i + 4] = ["second", out[i + 1]]  # "the next left but one"
        elif w == "behind" and out[i + 1 : i + 2] == ["the"] and set(out[i + 2 : i + 5]) & (_SIGNAL_WORDS | _RUN_ON_PLACES):
            out[i] = "after"  # "behind the second traffic light you take the next street right"
        elif (w in _BEND_VERBS and i and (out[i - 1] in ("road", "it", "street", "and", "which", "that") or out[i - 1] == "will"
                                          and out[i - 2 : i - 1] in (["road"], ["it"], ["street"]))
              or w in ("bend", "curve") and out[i - 1 : i] in (["the"], ["another"], ["a"])
              or w in ("round", "around") and out[i - 2 : i] in (["the", "road"], ["the", "street"])
              and out[i - 3 : i - 2] in (["follow"], ["following"], ["go"], ["keep"])):
            # "the road will bend to the right", "... and bends to the left", "around another bend to the right",
            # "follow the road round to the left": a bend is no junction
            j = i + 1
            while j < len(out) and out[j] in ("round", "around", "off", "away", "to", "the", "a", "bit", "sharply",
                                              "slightly", "gently"):
                j += 1
            if out[j : j + 1] in (["left"], ["right"]):
                k = j + 1
                if out[k : k + 2] == ["and", "then"]:  # "the road bends left and then (to the) right"
                    m = k + 2
                    while m < len(out) and out[m] in ("to", "the", "round", "around", "back"):
                        m += 1
                    if out[m : m + 1] in (["left"], ["right"]):
                        k = m + 1
                del out[i + 1 : k]  # "the road bends to the right": no side to turn to
                continue
        elif w in ("rather", "instead") and out[i + 1 : i + 3] in (["than", "turning"], ["of", "turning"]):
            out[i : i + 3] = ["without", "turning"]  # "go straight on rather than turning right"
        elif w in _PASSED_OPEN_FIRST:
            opened = next((o for o in _PASSED_OPEN if tuple(out[i : i + len(o)]) == o), None)
            if opened and (i == 0 or out[i - 1] in _CLAUSE_OPEN):
                out[i : i + len(opened)] = ["pass"]  # "once you've passed two sets of lights, take the next left"
        i += 1
    return out


def _turn_phrasings(words: list[str]) -> list[str]:
    """Ways of saying a turn: "pull into the second side street on the left" (a turn, not pulling over to park),
    "then left a third time" (again), "go straight through four intersections before turning left" (and then turn
    left)."""
    out = list(words)
    i = 0
    while i < len(out):
        w = out[i]
        if w == "pull" and out[i + 1 : i + 2] == ["into"] and set(out[i + 2 : i + 9]) & ({"left", "right"} | _ORDINAL_SET):
            out[i] = "turn"
        elif (w == "a" and out[i + 1 : i + 2] and out[i + 1] in ORDINAL_WORDS[1:] and out[i + 2 : i + 3] == ["time"]
              and i and out[i - 1] in ("left", "right")):
            out[i : i + 3] = ["again"]
        elif (w == "before" and out[i + 1 : i + 2] == ["turning"] and out[i + 2 : i + 3] in (["left"], ["right"])
              and {"through", "past", "cross", "straight"} & set(out[max(0, i - 8) : i])):
            out[i : i + 2] = [",", "then", "turn"]
        i += 1
    return out


def _turn_before(words: list[str]) -> list[str]:
    """"take the right just before the lights": a turn before a signal is a plain turn (the signal is not reached);
    the signal it comes before is left out."""
    out = list(words)
    i = 1
    while i < len(out) - 2:
        if out[i] == "before" and out[i - 1] in ("left", "right", "just", "immediately") and out[i + 1] == "the":
            j = i + 2 + (out[i + 2 : i + 3] in (["next"], ["first"]))
            k = j
            while k < len(out) and out[k] in _PLACE_FIRST_WORDS and out[k] != "one":
                k += 1
            s = i - (out[i - 1] in ("just", "immediately"))
            if k > j and _SIGNAL_WORDS & set(out[j:k]) and out[s - 1] in ("left", "right") and (
                    k == len(out) or out[k] in _CLAUSE_OPEN):
                del out[s:k]
                continue
        i += 1
    return out


def _not_until(words: list[str]) -> list[str]:
    """"don't turn off until the third left": the third left (the turns before it are passed)."""
    out = list(words)
    for i in range(len(out) - 4):
        if out[i] == "don't" and out[i + 1] == "turn":
            j = i + 2 + (out[i + 2 : i + 3] == ["off"])
            if out[j : j + 1] in (["until"], ["till"]) and out[j + 1 : j + 2] == ["the"] and \
                    out[j + 2 : j + 3] and out[j + 2] in ORDINAL_WORDS[1:] and out[j + 3 : j + 4] in (["left"], ["right"]):
                out[i : j + 1] = ["take"]
                break
    return out


#: what "past the ..." may pass that is a junction decision (a place, a turn, a count of them), not a landmark
_PASSABLE = frozenset({"left", "right", "lefts", "rights", "turn", "turns", "turning", "turnings", "junction", "junctions",
                       "intersection", "intersections", "crossroads", "crossroad", "crossing", "crossings", "corner",
                       "corners", "lights", "light", "signal", "signals", "stoplight", "stoplights", "set", "sets", "road",
                       "roads", "street", "streets", "one", "ones", "exit", "exits", "side", "next", "it", "them", "that",
                       "those", "this", "way", "ways", *ORDINAL_WORDS, *COUNT_WORDS})
#: the nouns of :data:`_PASSABLE` a typo may hide ("pass the traffic lghts", "just past the junctoin")
_PASSABLE_NOUNS = ("lights", "light", "signal", "signals", "junction", "junctions", "intersection", "crossroads",
                   "crossing", "corner", "corners", "turning", "street", "road", "stoplight", "traffic")
_LANDMARK_END = frozenset({",", ".", ";", "!", "?", ":", "and", "then", "take", "turn", "go", "make", "hang", "head",
                           "bear", "you", "keep", "carry", "continue", "on"})
_COUNTS_AND_ORDINALS = (*ORDINAL_WORDS, *COUNT_WORDS)
#: words a letter or two from a junction noun that are no typo of one ("just past the sign")
_NEAR_PLACES = frozenset({"sign", "signs", "design", "lighting"})
_PAST_TENSE_SUBJECT = frozenset({"i", "we", "they", "he", "she", "you've", "we've", "i've", "have", "had"})


def _landmarks_passed(words: list[str]) -> list[str]:
    """"past the big Tesco take the first right", "keep on this road past the school", "(avoid the satnav!)":
    passing or avoiding a landmark is travel, said "by the ..." (a landmark is no junction; "past the first left",
    "past the lights", "avoid the first right" stay); "the one I left my umbrella in": "left" after i / we / they
    is the verb, no side."""
    out = list(words)
    for i, w in enumerate(out):
        if w == "left" and i and out[i - 1] in _PAST_TENSE_SUBJECT:
            out[i] = "departed"
        elif w in ("past", "pass", "avoid", "leave", "cross") and out[i + 1 : i + 2] in (["the"], ["a"], ["an"]):
            j = i + 2
            while j < len(out) and j < i + 6 and out[j] not in _LANDMARK_END:
                j += 1
            obj = out[i + 2 : j]
            if obj and not set(obj) & _PASSABLE and (j == len(out) or out[j] in _LANDMARK_END) and not any(
                    _damerau_at_most(x, p, 2) for x in obj if len(x) > 3 and x not in _NEAR_PLACES
                    for p in _PASSABLE_NOUNS) and not any(
                    _damerau_at_most(x, p, 1) for x in obj if len(x) > 3 for p in _COUNTS_AND_ORDINALS):
                # (nor a typo of a count: "cross the fiast and the second crossroads", "cross the foour way")
                out[i] = "by"  # "pass the shell garage on your right": go by it (travel)
    return out


def _discourse_right(words: list[str]) -> list[str]:
    """"right, okay, left at the next junction", "oh, you're on the wrong side of town. right, okay, ...": "right,"
    opening a sentence (or after "oh," / "well,") before a discourse word (:data:`DISCOURSE_AFTER_RIGHT`, "okay",
    "this", "let") is a discourse word itself; dropped (the start of an instruction is the rule parser's and the
    clause reading's, as before)."""
    out = list(words)
    i = 0
    while i < len(out) - 2:
        opens = i == 0 or out[i - 1] in _SENTENCE_OPEN or out[i - 1] == "," and i >= 2 and out[i - 2] in _OPENERS and (
            i == 2 or out[i - 3] in _SENTENCE_OPEN)
        if out[i] == "right" and out[i + 1] == "," and opens and out[i + 2] in DISCOURSE_AFTER_RIGHT | {"let", "this"}:
            del out[i : i + 2]
            continue
        i += 1
    if out[:1] in (["oh"], ["well"], ["ok"], ["okay"]) and out[1:4] and out[1] == "," and out[2:3] == ["right"] and \
            out[3:4] == [","] and len(out) > 4 and out[4] in DISCOURSE_AFTER_RIGHT | {"let", "this"}:
        del out[2:4]
    return out


def _without_fillers(words: list[str]) -> list[str]:
    out: list[str] = []
    for w in words:
        if w in _FILLERS:
            continue
        if w == "," and (not out or out[-1] in (",", *_SENTENCE_OPEN)):
            continue
        out.append(w)
    return out


#: "over" after these, before a place, goes through it
_OVER_AFTER = frozenset({"go", "drive", "then", ",", "and", "carry", "keep", "you", "just", "right", "left"})  # not
# "straight over the intersection", which the generator writes and the model reads
_OVER_PLACES = frozenset({"lights", "light", "signal", "signals", "junction", "junctions", "crossing", "crossings",
                          "crossroads", "crossroad", "intersection", "intersections", "traffic"})
_THAN_AFTER = frozenset({"more", "less", "fewer", "rather", "other", "better", "further", "farther", "sooner", "later",
                         "bigger", "smaller", "longer", "shorter"})
_MOTION_BEFORE_PASSED = frozenset({"go", "drive", "carry", "keep", "continue", "went", "going", "on", "straight"})


#: the abbreviations of written directions (rally route sheets, notes, messages): SO = straight on, x-rds =
#: crossroads, jn / T-jn / TJ / "at the T" = junction, x2 = twice
_ABBREV_HINT = re.compile(r"SO|[Xx]-?r|[Jj]n|[Jj]ct|TJ|T\b|[xX]\s?[2-9]")  # any of them, before the regexes
#: SO in a text with small letters (in capitals, "SO" is the word "so")
_SO_ABBREVIATIONS: tuple[tuple[re.Pattern, str], ...] = (
    (re.compile(r"\bSO\b(?=\s*(?:[;,./)]|$|[xX]\s?\d))"), " straight on at the junction "),  # "SO x2; L at lights"
    (re.compile(r"\bSO\b"), " straight on "),
)
_ABBREVIATIONS: tuple[tuple[re.Pattern, str], ...] = (
    (re.compile(r"\b[Xx]-?(?:rds|roads|road|rd)\b"), " crossroads "),
    (re.compile(r"\b[Tt]-?(?:jn|jct|jnc)s?\b|\bTJs?\b"), " junction "),
    (re.compile(r"\b(?:jn|jct|jnc)s?\b", re.I), " junction "),
    (re.compile(r"(\bat|@|\bthe)(\s+)T\b(?![-'\w])"), r"\1\2junction"),
    (re.compile(r"\b(straight\s+(?:over|on))\s+(?=[xX]\s?\d)", re.I), r"\1 at the junction "),  # "straight over x2"
    (re.compile(r"\b[xX]\s?2\b"), " twice "),
)
_TIMES_RE = re.compile(r"\b[xX]\s?([3-9])\b")


def _abbreviations(text: str) -> str:
    shouted = not any(c.islower() for c in text)  # "RIGHT, SO PASS ONE TRAFFIC SIGNAL": capitals say nothing
    for pat, rep in _ABBREVIATIONS if shouted else _SO_ABBREVIATIONS + _ABBREVIATIONS:
        text = pat.sub(rep, text)
    return _TIMES_RE.sub(lambda m: f" {COUNT_WORDS[int(m.group(1)) - 1]} times ", text)


#: what "in the ..." names when it places a decision ("in the semaphore", "in the second crossing", "in the third")
_IN_THE_PLACES = frozenset({"traffic", "light", "lights", "signal", "signals", "crossing", "crossroad", "crossroads",
                            "intersection", "junction", "corner", "street"})


def _in_the_place(out: list[str], k: int) -> bool:
    """Whether ``out[k:]`` names a junction or traffic light, with or without an ordinal."""
    if k < len(out) and out[k] == "next":
        k += 1
    elif k < len(out) and out[k] in _ORDINAL_SET:
        k += 1
        if k >= len(out) or out[k] in _PAUSES or out[k] in ("turn", "to", "go", "take", "enter"):
            return True  # "in the third turn to the right"
    return k < len(out) and out[k] in _IN_THE_PLACES


#: keys of written-out plans ("Action: turn right. Location: second traffic signal.", {"turn": "left", "at": ...})
_ACTION_KEYS = frozenset({"action", "manoeuvre", "maneuver", "direction", "dir", "do", "cmd", "move", "turn"})
_LOCATION_KEYS = frozenset({"location", "where", "position", "at", "node", "place", "loc"})
_CSV_ACTION = _ACTION_KEYS
_CSV_PLACE = _LOCATION_KEYS
_CSV_ORDINAL = frozenset({"ordinal", "nth", "n", "count", "number"})
_CSV_TYPE = frozenset({"type", "kind"})
_CSV_KEYS = _CSV_ACTION | _CSV_PLACE | _CSV_ORDINAL | _CSV_TYPE | {"step", "seq", "leg", "no", "id", "#"}
_CSV_SPLIT = re.compile(r"\s*[,;\t]\s*")


def _csv_plan(text: str) -> str | None:
    """A plan pasted as a table ("step,action,location" then "1,left,3rd junction", ...): each row said as a
    direction ("left at the 3rd junction."); None when the text is no such table."""
    lines = [ln.strip() for ln in text.strip().splitlines() if ln.strip()]
    if len(lines) < 2:
        return None
    head = [h.lower() for h in _CSV_SPLIT.split(lines[0])]
    if len(head) < 2 or not set(head) <= _CSV_KEYS or not set(head) & _CSV_ACTION:
        return None
    table = [_CSV_SPLIT.split(ln) for ln in lines[1:]]
    if any(len(cells) != len(head) for cells in table):
        return None
    for c, h in enumerate(head):  # a column that counts the rows (1, 2, 3, ...) numbers the steps, whatever its name
        if h in _CSV_ORDINAL and [cells[c] for cells in table] == [str(k + 1) for k in range(len(table))]:
            head[c] = "step"
    rows = []
    for cells in table:
        row = dict(zip(head, cells))
        act = next(row[h] for h in head if h in _CSV_ACTION)
        place = next((row[h] for h in head if h in _CSV_PLACE), "")
        nth = next((row[h] for h in head if h in _CSV_ORDINAL), "")
        kind = next((row[h] for h in head if h in _CSV_TYPE), "")
        if nth.isdigit():
            nth = ORDINAL_WORDS[int(nth) - 1] if 0 < int(nth) <= len(ORDINAL_WORDS) else nth
        where = " ".join(x for x in (nth, kind) if x) or place
        rows.append(f"{act} at the {where}" if where else act)
    return " . ".join(rows) + " ."


def _turn_list_before(out: list[str], k: int) -> bool:
    """Whether the piece before ``out[k]`` (a comma, "then", "again", "after") is a turn of a list of turns ("turn on
    the left, on the right", "turn right twice, then on the left": yes; "we're the big white house at the end, on
    the left", "the car park is then on the right": no)."""
    j = k + 1
    while j > 0 and out[j - 1] in _LIST_JOINERS:
        j -= 1
    e = j
    while j > 0 and out[j - 1] not in _CLAUSE_BREAKS:
        j -= 1
    piece = out[j:e]
    return bool({"left", "right", "turn", "twice"} & set(piece)) and not _NOT_A_TURN_LIST.intersection(piece) and not (
        out[k] == "then" and k and out[k - 1] in ("is", "are", "be", "it's"))


_LIST_JOINERS = frozenset({",", "then", "after", "again", "and"})
_NOT_A_TURN_LIST = frozenset({"is", "are", "be", "see", "stop", "park", "it's", "destination", "we're", "number",
                              "arrive", "house"})


def split_words(text: str) -> list[str]:
    """Lower-cased words and punctuation marks, numerals canonicalised; a capital L or R standing alone is the side
    ("left" / "right") and "@" is "at"."""
    text = _raw_text(text)
    out: list[str] = []
    rewrite = _REWRITE.get
    for w in _WORD_RE.findall(text):
        r = rewrite(w)
        if r is not None:
            out.extend(r)
        elif w[0].isdigit():  # another number ("11", "25th", "1.2")
            out.append(NUM)
        else:
            out.append(w)
    for i in range(1, len(out) - 1):
        if out[i] in _ORDINAL_SET and ((out[i - 1] in _NAME_BEFORE or out[i - 1] in _COMPASS) and out[i + 1] in _STREET_NOUNS and not any(
                w in ("left", "right") and out[k - 2] in ("to", "on") for k, w in enumerate(out[i + 2 : i + 6], i + 2))
                or out[i - 1] == "of" and out[i - 2 : i - 1] == ["corner"]):
            # "onto 5th street", "the corner of fifth and main": a name (not "into second street to your right": the
            # second one)
            out[i] = NUM
    if _FILLERS.intersection(out):
        out = _without_fillers(out)
    out = _calques(_word_readings(out))
    if "" in out:
        out = [w for w in out if w]
    return _phrasings(out)


def _raw_text(text: str) -> str:
    """The text before it is split into words: tables, abbreviations, side letters, road numbers, step breaks,
    dashes, list marks, brackets and fields made pauses, lower case."""
    if "-" in text:
        text = _SPOKEN_DIGITS_RE.sub(" 0 ", text)  # "unit four-one", "number one-seven": a number, no count
    if "\n" in text and ("," in text or ";" in text or "\t" in text):
        text = _csv_plan(text) or text  # "step,action,location" then its rows
    if _ABBREV_HINT.search(text):
        text = _abbreviations(text)
    if "l" in text or "r" in text or "L" in text or "R" in text:
        text = _SIDE_LETTER_RE.sub(_side_letter, text)
    if _ROAD_NUMBER_HINT.search(text):
        text = _ROAD_NUMBER_RE.sub(" route ", text)  # "onto A4", "the B3", "take I-95": a road's name, no count
    if "\n" in text or ">" in text or "\u2192" in text:
        text = _STEP_BREAK_RE.sub(" . ", text)  # map-app steps: "Turn left > 2nd right", one step a line
    text = _DASH_RE.sub(" , ", text.replace("@", " at "))
    if "." in text or ")" in text:
        text = _numbered_list(text) if _LIST_ONE_RE.search(text) else _LIST_MARK_RE.sub(_list_mark, text)
    if "{" in text or "=" in text or "_" in text or '"' in text:
        text = text.replace("_", " ").replace('"', " ").replace("{", " ; ").replace("}", " ; ").replace("=", " : ")
    if "(" in text or ")" in text or "[" in text or "/" in text:
        text = _BRACKETS_RE.sub(" , ", text)  # "(sorry, i mean the second set)", "R @ T / 2nd L": pauses
    text = text.lower().replace("\u2019", "'").replace("\u2018", "'").replace("`", "'")
    if "/" in text:
        text = _FRACTION_RE.sub(" 0.5 ", text)  # "after 1/2 mile": a distance, not the numbers one and two
    if "8" in text:
        text = _ALNUM_RE.sub(lambda m: _ALNUM_VARIANTS[m.group(0)], text)  # "str8": texting
    return text


def _word_readings(out: list[str]) -> list[str]:
    """Word by word: arrivals said as "it is the ...", "over the lights", dictation's homophones, "please"."""
    out = list(out)
    for i, w in enumerate(out):
        if w == "it" and out[i + 1 : i + 3] == ["is", "the"] and (not i or out[i - 1] in _CLAUSE_OPEN):
            out[i : i + 2] = ["it's", ""]  # "it is the third house on the left": as "it's the ..."
        elif (w in ("over", "across") and i and out[i - 1] in _OVER_AFTER and out[i + 1 : i + 2] != ["at"]
              and set(out[i + 1 : i + 5]) & _OVER_PLACES):
            out[i] = "through"  # "go over two traffic lights", "straight over the next crossing"
        elif w in ("it'll", "itll") and out[i + 1 : i + 3] == ["be", "the"]:
            out[i : i + 2] = ["it's", ""]  # "and it'll be the third house on the right": an arrival
        elif w in ("we're", "i'm") and out[i + 1 : i + 2] == ["the"]:
            out[i] = "it's"  # "then we're the second house on the right": an arrival, as "it's the ..." (the model knows it)
        elif w == "write" and (out[i + 1] if i + 1 < len(out) else "") not in _NOT_RIGHT_BEFORE:
            out[i] = "right"  # dictation: "turn write at the next junction" (not "so write it down")
        elif w == "than" and (not i or out[i - 1] not in _THAN_AFTER):
            out[i] = "then"  # dictation: "turn left than right" (not "more than two")
        elif w == "please" and i and out[i - 1] == "," and out[i + 1 : i + 2] == [","] and out[i + 2 : i + 3] in (
                ["at"], ["into"], ["onto"], ["when"]):
            out[i - 1 : i + 2] = ["", "", ""]  # "turn left, please, at the traffic lights"
        elif w == "passed" and i and out[i - 1] in _MOTION_BEFORE_PASSED:
            out[i] = "past"  # "go passed the first left"
    return out


def _calques(out: list[str]) -> list[str]:
    """Word by word: numbered and signalised places, other languages' habits ("in the semaphore", "turn on the
    left"), past tenses and gerunds of the route's verbs, typos that are words, call signs."""
    out = list(out)
    for i, w in enumerate(out):
        if w in _NUMBERED_PLACES and out[i + 1 : i + 2] and out[i + 1] in COUNT_WORDS and (
                i + 2 == len(out) or out[i + 2] in _AFTER_PLACE_NUMBER):
            ordinal = ORDINAL_WORDS[COUNT_WORDS.index(out[i + 1])]  # "at intersection 2: turn left": the second one
            out[i : i + 2] = [ordinal, w] if i and out[i - 1] == "the" else ["the", ordinal, w]
        elif w == "no" and out[i + 1 : i + 2] == ["."] and out[i + 2 : i + 3] and out[i + 2] in COUNT_WORDS and i and \
                out[i - 1] in _NUMBERED_PLACES | {"left", "right"}:
            out[i : i + 2] = ["number", ""]  # "traffic light no. 2", "take left no. 4"
        elif w in ("signalized", "signalled", "signaled") and out[i + 1 : i + 2] and out[i + 1] in _JUNCTION_NOUNS:
            out[i : i + 2] = ["traffic", "light"]  # "at the next signalised junction": at the next traffic light
        elif w in ("unsignalized", "unsignalised") and out[i + 1 : i + 2] and out[i + 1] in _JUNCTION_NOUNS:
            out[i] = ""
        elif w == "in" and out[i + 1 : i + 2] == ["the"] and _in_the_place(out, i + 2):
            out[i] = "at"  # "in the semaphore turn to the right", "in the second crossing": at
        elif w in ("turn", "go", "enter") and out[i + 1 : i + 2] in (["on"], ["at"], ["to"], ["in"]) and (
                out[i + 2 : i + 3] in (["left"], ["right"]) or out[i + 2 : i + 3] == ["the"]
                and out[i + 3 : i + 4] in (["left"], ["right"])):
            out[i + 1 : i + (3 if out[i + 2] == "the" else 2)] = [""] * (2 if out[i + 2] == "the" else 1)
            if w == "enter":
                out[i] = "turn"  # "turn on the left", "go on the right at the traffic light", "enter at the right"
        elif w == "at" and out[i + 1 : i + 2] in (["left"], ["right"]) and i and (out[i - 1] in _ORDINAL_SET or out[i - 1]
                                                                                in ("one", "street", "crossing")):
            out[i] = ""  # "take the third at left": the third left
        elif w == "no" and out[i + 1 : i + 2] in (["take"], ["turn"]) and (not i or out[i - 1] in _CLAUSE_OPEN | {
                "crossroad", "crossing", "junction", "intersection", "light", "lights"}):
            out[i] = "don't"  # "at crossroad no turn left", "no take the first to the left"
        elif w == "time" and i and out[i - 1] in COUNT_WORDS[1:]:
            out[i] = "times"  # "turn right two time"
        elif w == "passed" and (not i or out[i - 1] in _CLAUSE_OPEN | {"once"}) and out[i + 1 : i + 2] in (
                ["the"], *([c] for c in COUNT_WORDS)):
            out[i] = "pass"  # "Passed the semaphore, turn on the left": once past it
        elif w == "with" and out[i + 1 : i + 2] == ["no"] and out[i + 2 : i + 3] in (["left"], ["right"]) and \
                out[i + 3 : i + 4] == ["turn"]:
            out[i : i + 4] = ["without", "turning", out[i + 2], ""]  # "with no right turn"
        elif w == "on" and out[i + 1 : i + 2] == ["the"] and out[i + 2 : i + 3] in (["left"], ["right"]) and i and (
                out[i - 1] in (",", "then", "again", "after") and _turn_list_before(out, i - 1)
                or out[i - 1] in _PLACE_WORDS_ON and "at" in out[max(0, i - 5) : i]
                and not _VERB_WORDS_ON.intersection(out[max(0, i - 6) : i])) and (
                i + 3 == len(out) or out[i + 3] in _PAUSES | {"then", "and", "twice", "again"}):
            # "turn on the left, on the right, then on the left"; "at the next semaphore on the left": turns
            out[i : i + 2] = ["turn", ""] if out[i - 1] in _PLACE_WORDS_ON else ["", ""]
        elif w in ("might", "mights") and i and out[i - 1] in ("stop", "traffic"):
            out[i] = "light" if w == "might" else "lights"  # "at the fourth stop might": a typo (might is a word)
        elif w == "passed" and i and out[i - 1] in ("we", "i", "they", ",", "and", "then") and out[i + 1 : i + 2] and \
                out[i + 1] in _OBJECT_START:
            out[i] = "pass"  # "we passed two turnings on the right and took the third"
        elif w in ("crossing", "crossings") and i and out[i - 1] in ("zebra", "pedestrian", "pelican", "puffin", "level",
                                                                     "railway", "rail", "school"):
            out[i] = "crosswalk"  # "after the zebra crossing, take the next left": a landmark, no junction
        elif w in _VERB_FORMS and out[i + 1 : i + 2] and out[i + 1] in _OBJECT_START and not (
                w in ("turning", "crossing") and i and (out[i - 1] in _NOUN_BEFORE_GERUND
                                                        or len(out[i - 1]) > 4 and _damerau_at_most(out[i - 1], "without", 2))):
            out[i] = _VERB_FORMS[w]  # "we skipped the first left and took the second", "would you mind skipping ..."
        if w in ("unit", "car", "van", "truck", "cab", "taxi", "bus", "mobile") and out[i + 1 : i + 2] and \
                out[i + 1] in COUNT_WORDS:
            out[i + 1] = NUM  # "unit four, take the third right": a call sign
        elif w in ("left", "right") and out[i + 1 : i + 2] and out[i + 1] in _ORDINAL_SET and i and (
                out[i - 1] in _ORDINAL_SET):
            out[i : i + 1] = [w, ","]  # "4th left 2nd right 3rd left": a list
    return out


_BLOCK_VERBS = frozenset({"go", "drive", "head", "continue", "carry", "keep", "proceed", "walk", "travel"})
_BLOCK_FILL = frozenset({"down", "up", "on", "over", "along", "straight", "ahead", "forward", "another", "about",
                         "just", "for"})
_BLOCK_AFTER = frozenset({"down", "up", "on", "further", "farther", "ahead", "along", "more", "over", "straight"})


def _blocks(words: list[str]) -> list[str]:
    """American directions count blocks: "go two blocks and turn left" turns at the second intersection, so the
    car goes straight through one first ("go 3 blocks, hang a right" = NR NR R; "in two blocks turn right";
    "then a block and a left" = L). The blocks are read as the junctions passed before the next decision."""
    out: list[str] = []
    i, n = 0, len(words)
    while i < n:
        w = words[i]
        if w in ("block", "blocks") and out and i + 1 < n and words[i + 1] != "of":
            j = len(out) - 1
            if out[j] == "more" and j:  # "two more blocks"
                j -= 1
            count = 1 if out[j] in ("a", "one", "another") else (COUNT_WORDS.index(out[j]) + 1 if out[j] in COUNT_WORDS
                                                                 else 0)
            if count:
                k = j
                while k > 0 and out[k - 1] in _BLOCK_FILL:
                    k -= 1
                if k > 0 and out[k - 1] in _BLOCK_VERBS | {"in"}:
                    k -= 1
                i += 1
                while i < n and words[i] in _BLOCK_AFTER:
                    i += 1
                del out[k:]
                if count > 1:
                    out += ["go", "straight", "through", COUNT_WORDS[count - 2],
                            "junction" if count == 2 else "junctions"]
                    if i < n and words[i] not in _PAUSES and words[i] not in ("and", "then"):
                        out.append(",")
                elif i < n and words[i] in (",", "and") and (not out or out[-1] in _PAUSES | {"and", "then"}):
                    i += 1  # "go a block and hang a left": the left
                continue
        out.append(w)
        i += 1
    return out


#: words of a clause that say a landmark is seen or passed, or where the car starts ("with the lake to your left")
_POSITION_CUES = frozenset({"with", "see", "pass", "passing", "past", "by", "orient", "facing", "face", "begin", "start",
                            "starts", "begins", "starting",
                            "notice", "spot", "running", "lined", "behind", "opposite", "is", "are", "be", "sits",
                            "stands", "drop", "dropoff", "pickup"})
#: words before a side that make it part of a decision ("take the road on your left", "the second one on the right")
_POSITION_BLOCKS = frozenset({"turn", "turns", "turning", "turnings", "take", "hang", "bear", "veer", "swing", "junction",
                              "junctions", "intersection", "intersections", "crossroads", "crossroad", "crossing",
                              "crossings", "corner", "corners", "lights", "light", "signal", "signals", "stoplight",
                              "stoplights", "set", "sets", "exit", "exits", "one", "ones", "it", "them", "that",
                              "those", "this", "next", "lefts", "rights", "road", "roads", "street", "streets",
                              "left", "right", "side", "first", "last", "once", "after", "before", "then", "don't",
                              "not", "skip", "miss", "ignore", "avoid", "way", "ways", "followed", "available",
                              "turnoff", "turnoffs", "opening", *ORDINAL_WORDS, *COUNT_WORDS,
                              # arrivals keep their words ("your destination is on the right")
                              "destination", "arrive", "arrived", "stop", "pull", "house", "home", "door",
                              "address", "number"})
_CLAUSE_BREAKS = frozenset({".", ";", "!", "?", ":", ","})
_ORDINALS_AND_PLACES = (*ORDINAL_WORDS, *_PASSABLE_NOUNS)


def _position_filler(before: list[str], k: int) -> bool:
    """Whether ``before[k]`` is travel or a start, not part of a decision: "make your way", "down the road",
    "next to", "so that", "a bus stop"."""
    x, prev = before[k], before[k - 1] if k else ""
    return (x == "make" and before[k + 1 : k + 2] == ["your"] or x == "way" and prev == "your"
            or x in ("road", "street") and before[k - 2 : k - 1] in (["along"], ["down"], ["up"])
            or x == "next" and before[k + 1 : k + 2] == ["to"] or x == "that" and prev == "so" or x == "stop" and prev == "bus")


def _landmark_sides(words: list[str]) -> list[str]:
    """"Begin with the lake to your left", "you'll see a dry cleaner and a nail salon on the left", "proceed with
    the tracks running along your left side": where a clause places a landmark beside the car and names no
    turn or junction before the side, the side is the landmark's position, not a decision (convention 7): the
    position phrase is dropped. "Take the road on your left" and "the second one on the right" stay."""
    out: list[str] = []
    i, n = 0, len(words)
    start = 0  # where the current clause starts in out
    while i < n:
        w = words[i]
        if w in _CLAUSE_BREAKS:
            out.append(w)
            start = len(out)
            i += 1
            continue
        if w in ("at", "in") and words[i + 1 : i + 2] in (["left"], ["right"]) and i + 2 >= n or \
                w in ("at", "in") and words[i + 1 : i + 2] in (["left"], ["right"]) and words[i + 2] in _CLAUSE_BREAKS:
            before = out[start:]  # "you will see the stadium at right", "hotel is in left"
            if _POSITION_CUES.intersection(before) and not _POSITION_BLOCKS.intersection(before):
                i += 2
                continue
        if (w in ("to", "on", "along", "at") or w == "by" and words[i + 1 : i + 2] == ["your"]) and i + 2 < n and \
                words[i + 1] in ("your", "the") and \
                words[i + 2] in ("left", "right"):
            before = out[start:]
            verbs = {x for k, x in enumerate(before) if not _position_filler(before, k)}
            if _POSITION_CUES.intersection(before) and not _POSITION_BLOCKS.intersection(verbs) and not any(
                    _damerau_at_most(x, o, 1) for x in verbs if len(x) > 3 for o in _ORDINALS_AND_PLACES):
                # (nor a typo of one: "followed by the teird on the right")
                j = i + 3
                if words[j : j + 1] == ["hand"]:
                    j += 1
                if words[j : j + 1] == ["side"]:
                    j += 1
                    if words[j : j + 1] == ["of"] and words[j + 1 : j + 2] == ["the"] and \
                            words[j + 2 : j + 3] in (["street"], ["road"]):
                        j += 3
                i = j
                continue
        out.append(w)
        i += 1
    return out


_MIRROR_WORDS = frozenset({"mirror", "mirrors", "signal", "manoeuvre", "maneuver", "and", ","})


def _mirror_signal(words: list[str]) -> list[str]:
    """"Mirrors, signal, and take the next right": the driving lesson's mirror-signal-manoeuvre routine; its
    "signal" is the verb (indicate), not a traffic signal. The routine is dropped, a pause kept."""
    out: list[str] = []
    i, n = 0, len(words)
    while i < n:
        if words[i] in ("mirror", "mirrors"):
            j = i + 1
            while j < n and words[j] in _MIRROR_WORDS:
                j += 1
            if "signal" in words[i:j]:
                out.append(",")
                i = j
                continue
        out.append(words[i])
        i += 1
    return out


_TURN_NUMBERS = frozenset(ORDINAL_WORDS) | {"next", "last", "final", "1st"}


def _enumerated_turns(words: list[str]) -> list[str]:
    """"Your first turn is a right at the lights. Your second turn is ...", "The first turn is at the third
    traffic light, where you turn left": the ordinal numbers the route's turns, it counts no junction; the words
    that number the turn are dropped ("a right at the lights", "at the third traffic light, where ...")."""
    out: list[str] = []
    i, n = 0, len(words)
    while i < n:
        opens = not out or out[-1] in _PAUSES or out[-1] in ("and", "then")
        if opens and words[i] in ("your", "the", "my") and i + 3 < n and words[i + 1] in _TURN_NUMBERS and \
                words[i + 2] == "turn":
            j = i + 3
            if words[j : j + 2] == ["will", "be"]:
                j += 2
            elif words[j] in ("is", "comes"):
                j += 1
            else:
                out.append(words[i])
                i += 1
                continue
            i = j
            continue
        out.append(words[i])
        i += 1
    return out


_CROSS_VERBS = frozenset({"crossing", "passing", "leaving", "clearing"})
#: the places "after crossing ..." passes (singular; :data:`_PLURAL` and :data:`_SINGULAR` give the other number)
_CROSS_NOUNS = frozenset({"signal", "light", "junction", "intersection", "crossing", "crossroad", "stoplight"})


def _after_crossing(words: list[str]) -> list[str]:
    """"after crossing two signals take right", "after crossing the second signal take left", "after passing
    one more junction turn left": the places are passed first, then the turn (the Nth one passed is N of them):
    read as "go through two signals , then take right"."""
    out: list[str] = []
    i, n = 0, len(words)
    while i < n:
        if words[i] == "after" and i + 1 < n and words[i + 1] in _CROSS_VERBS and (not out or out[-1] in _CLAUSE_OPEN):
            j = i + 2
            if j < n and words[j] == "the":
                j += 1
            count = "one"
            if j < n and words[j] in _ORDINAL_SET:
                count, j = COUNT_WORDS[ORDINAL_WORDS.index(words[j])], j + 1
            elif j < n and words[j] in COUNT_WORDS:
                count, j = words[j], j + 1
                if j < n and words[j] == "more":
                    j += 1
            if j < n and words[j] == "traffic":
                j += 1
            kind = _SINGULAR.get(words[j], words[j]) if j < n else ""
            if kind in _CROSS_NOUNS:
                out += ["go", "through", count, _PLURAL[kind] if count != "one" else kind, ","]
                j += 1
                if j < n and words[j] == ",":
                    j += 1
                if j < n and words[j] != "then":
                    out.append("then")
                i = j
                continue
            if words[i + 2 : i + 3] == ["the"]:  # "after crossing the railway bridge take right": after the landmark
                out.append("after")
                i += 2
                continue
        out.append(words[i])
        i += 1
    return out


_FIELD_ENDS = frozenset({".", ";", ",", ":"})


def _key_values(words: list[str]) -> list[str]:
    """A plan written as fields: "action: turn right. location: second traffic signal." / "location: first
    crossroads. action: go straight." / "turn: right, at: next traffic light": each action is said at its
    location ("turn right at the second traffic signal"); other keys ("note:", "remarks:") are dropped."""
    fields: list[tuple[str, list[str]]] = []  # (kind, value words) in order; kind: action, location, other, text
    i, n = 0, len(words)
    cur: tuple[str, list[str]] | None = None
    while i < n:
        w = words[i]
        if i + 1 < n and words[i + 1] == ":" and w.isalpha() and (i == 0 or words[i - 1] in _FIELD_ENDS | {"leg", "step"}
                                                                  or words[i - 1] in COUNT_WORDS):
            kind = "action" if w in _ACTION_KEYS else "location" if w in _LOCATION_KEYS else "other"
            cur = (kind, [])
            fields.append(cur)
            i += 2
            continue
        if w in (".", ";") and cur is not None:
            cur = None
            i += 1
            continue
        if cur is None:
            cur = ("text", [])
            fields.append(cur)
        cur[1].append(w)
        i += 1
    if not any(k == "action" for k, _ in fields) or not any(k == "location" for k, _ in fields):
        return words
    out: list[str] = []
    used = [False] * len(fields)
    loc_first = next(k for k, _ in fields if k in ("action", "location")) == "location"
    for a, (kind, val) in enumerate(fields):
        if kind != "action" or used[a]:
            continue
        act = [w for w in val if w != ","]
        loc = None
        for b in ((a - 1, a + 1) if loc_first else (a + 1, a - 1)):  # its location: as the plan pairs them
            if 0 <= b < len(fields) and fields[b][0] == "location" and not used[b]:
                loc, used[b] = [w for w in fields[b][1] if w != ","], True
                break
        used[a] = True
        if loc:
            out += act + ["at"] + ([] if loc[0] in ("the", "a") else ["the"]) + loc + ["."]
        else:
            out += act + ["."]
    return out  # a location with no action, and words outside the fields, say no decision of their own


_THIS_PLACES = frozenset({"one", "junction", "corner", "crossroads", "crossroad", "intersection", "crossing", "turning"})
_LIGHT_WORDS = _SIGNAL_WORDS | {"set"}
_THIS_JUNCTIONS = _THIS_PLACES - {"one"}
_ONCE_SUBJECT = frozenset({"you're", "we're", "you've", "we've", "you", "we"})
_HERE_TURN_BEFORE = frozenset({"turn", "go", "hang", "take", "make", "bear", "a", "the", "then", "and"})


def _deixis(words: list[str]) -> list[str]:
    """Directions given as the car goes, pointing: "not this one, the next one, left here", "straight over this
    junction", "go through these lights", "not these, the next ones", "left once you're past them". The junction
    pointed at is the next one: "this one" / "this junction" / "here" (as a place) = the next junction, "this
    left" = the next left, "these lights" / "these ones" / "these" after lights = the next lights; "left here" =
    left; "once you're past / through" = after."""
    out: list[str] = []
    i, n = 0, len(words)
    lights_last = False
    while i < n:
        w = words[i]
        nxt = words[i + 1] if i + 1 < n else ""
        if w in _LIGHT_WORDS:
            lights_last = True
        elif w in _THIS_JUNCTIONS or w in ("left", "right") and out[-1:] in (["the"], ["next"]):
            lights_last = False
        after_connective = bool(out) and (out[-1] in ("after", "from", "before", "like", "do", "of")  # "after this, left"
                                          or len(out[-1]) > 3 and _damerau_at_most(out[-1], "after", 1))  # "aftr this"
        if w == "this" and nxt in _THIS_PLACES and not after_connective:
            side_last = any(x in ("left", "right", "lefts", "rights") for x in out[-4:])
            out += (["the", "next", "lights"] if lights_last else ["the", "next", "one"] if side_last
                    else ["the", "next", "junction"]) if nxt == "one" else ["the", "next", nxt]
            i += 2
            continue
        if w == "this" and nxt in ("left", "right", "light", "signal", "set") and not after_connective:
            out += ["the", "next"] + (["lights"] if nxt in ("light", "signal") else [nxt])
            i += 2
            if nxt == "set" and words[i : i + 2] == ["of", "lights"]:
                out += ["of", "lights"]
                i += 2
            continue
        if w == "these" and (nxt in ("lights", "signals", "ones", "traffic") or lights_last):
            out += ["the", "next", "lights"]
            i += 2 if nxt in ("lights", "signals", "ones") else 3 if nxt == "traffic" else 1
            continue
        if w == "here" and out and out[-1] in ("left", "right") and (
                len(out) > 1 and out[-2] in _HERE_TURN_BEFORE or nxt not in (",", "is", "please", "")):
            i += 1  # "left here", "turn right here": the next one (not "right here, driver", "right here is fine")
            continue
        if w == "here" and out and out[-1] in ("not", "turn", "over", "across", "through", "straight", "on", "nope"):
            out += (["the", "next", "junction"] if out[-1] in ("over", "across", "through")
                    else ["at", "the", "next", "junction"])
            i += 1
            continue
        if w == "once" and (nxt in ("past", "through") or nxt in _ONCE_SUBJECT and words[i + 2 : i + 3] in (
                ["past"], ["through"], ["are"])):
            j = i + 1
            while j < n and words[j] in _ONCE_SUBJECT | {"are"}:
                j += 1
            if j < n and words[j] in ("past", "through"):
                out.append("after")  # "left once you're past them": after them
                i = j + 1
                continue
        out.append(w)
        i += 1
    return out


_PASS_WORDS = frozenset({"through", "past", "over", "across"})


def _after_same_lights(words: list[str]) -> list[str]:
    """"go straight through the lights and right after the lights", "go through the stoplight. turn left at the next
    intersection after the stoplight": the lights named after "after" are the ones just passed (said again), not
    another set: "after them"."""
    out = list(words)
    turns: set[int] = set()  # where a bare side before "after them" is the turn
    for i in range(2, len(out) - 1):
        if out[i] != "after" or out[i + 1] != "the":
            continue
        j = i + 2
        noun = out[j] if j < len(out) else ""
        if noun == "traffic" and j + 1 < len(out):
            j, noun = j + 1, out[j + 1]
        if noun not in _SIGNAL_WORDS:
            continue
        back = out[max(0, i - 12) : i]
        k = max((m for m, x in enumerate(back) if x in _PASS_WORDS), default=None)
        if k is None:
            continue
        named_after = noun in back[k + 1 : k + 5] or noun in ("light", "lights") and "lights" in back[k + 1 : k + 5]
        named_before = back[k + 1 : k + 2] in ([","], ["and"], ["then"]) and noun in back[max(0, k - 6) : k]
        if not (named_after or named_before):  # "through the lights and ...", "up to the lights, go straight through,"
            continue
        if sum(x in ("left", "right") for x in back[k:]) > 1:
            continue  # a turn between: "... through the lights, left, then right after the lights"
        out[i + 1 : j + 1] = ["them"] + [""] * (j - i - 1)
        if out[i - 1] in ("left", "right") and out[i - 2] in ("and", ",", "then"):
            turns.add(i - 1)  # "and right after them": the turn (not "just after them")
    return [x for k, w in enumerate(out) if w for x in (("turn", w) if k in turns else (w,))]


def _phrasings(out: list[str]) -> list[str]:
    """The readings of phrasings, in order, each where its words occur (the second half of :func:`split_words`)."""
    if "this" in out or "these" in out or "here" in out or "once" in out:
        out = _deixis(out)
    if "signal" in out and ("mirrors" in out or "mirror" in out):
        out = _mirror_signal(out)
    if "blocks" in out or "block" in out:
        out = _blocks(out)
    if "after" in out and _CROSS_VERBS.intersection(out):
        out = _after_crossing(out)
    if "after" in out and _PASS_WORDS.intersection(out) and _SIGNAL_WORDS.intersection(out):
        out = _after_same_lights(out)
    if ":" in out and _ACTION_KEYS.intersection(out):
        out = _key_values(out)
    if "turn" in out and ("is" in out or "comes" in out or "will" in out):
        out = _enumerated_turns(out)
    if ("left" in out or "right" in out) and _POSITION_CUES.intersection(out):
        out = _landmark_sides(out)
    if "one" in out and "," in out:
        out = _spoken_list(out)
    if "last" in out:
        out = _the_last(out)
    if "until" in out or "till" in out:
        out = _not_until(out)
    if "before" in out:
        out = _turn_before(out)
    if "pull" in out or "time" in out or "turning" in out:
        out = _turn_phrasings(out)
    if _PHRASING_HINTS.intersection(out):
        out = _more_phrasings(out)
    if "right" in out and "," in out:
        out = _discourse_right(out)
    if "past" in out or "pass" in out or "avoid" in out or "leave" in out or "cross" in out or "left" in out and \
            _PAST_TENSE_SUBJECT.intersection(out):
        out = _landmarks_passed(out)
    if "away" in out:
        out = _straight_away(out)
    if "after" in out:
        out = _after_next(out)
    if _TIME_UNITS.intersection(out) or _DISTANCE_UNITS.intersection(out):
        out = _durations(out)
    if "set" in out or "sets" in out:
        out = _sets(out)
    if _GO_TO_VERBS.intersection(out):
        out = _go_to_then_there(out)
    if "is" in out or "'s" in out or "there's" in out or "there'll" in out or "see" in out:
        out = _references(out)
    if _PLACE_FIRST_HINTS.intersection(out):
        out = _place_first(out)
    if "not" in out:
        out = _not_the_other(out)
    if "at" in out and _SIGNAL_WORDS.intersection(out):
        out = _bare_ordinal_signal(out)
    return _run_on(out)


_SENTENCE_ENDS = frozenset({".", "!", "?", ";"})
_REFER_VERBS = frozenset({"skip", "ignore", "miss", "pass", "avoid", "take", "forget"})
_THERE_BE = (("there's",), ("there", "is"), ("there'll", "be"), ("there", "will", "be"), ("you'll", "see"),
             ("you", "will", "see"))


def _description(unit: list[str]) -> tuple[str, str] | None:
    """(ordinal, side) of a sentence that describes a turn instead of giving it ("the first right is a dead end",
    "there's a left turn coming up", "there'll be a road on your left"), else None."""
    ws = [w for w in unit if w not in _SENTENCE_ENDS and w != ","]
    while ws[:1] in (["then"], ["and"], ["so"], ["but"]):
        ws = ws[1:]
    if ws[:1] == ["the"] and len(ws) > 3:
        k = 1
        ordinal = ws[k] if ws[k] in ORDINAL_WORDS or ws[k] == "next" else "first"
        k += ws[k] in ORDINAL_WORDS or ws[k] == "next"
        if k < len(ws) and ws[k] in ("left", "right"):
            side = ws[k]
            k += 1
            if k < len(ws) and ws[k] in ("turn", "turning", "road", "street", "one"):
                k += 1
            if k < len(ws) and ws[k] in ("is", "'s", "was", "goes", "leads"):
                return ordinal, side
        return None
    for lead in _THERE_BE:
        if tuple(ws[: len(lead)]) == lead:
            rest = ws[len(lead) :]
            sides = [w for w in rest if w in ("left", "right")]
            if rest[:1] in (["a"], ["an"], ["one"]) and len(sides) == 1 and not set(rest) & (_TURN_VERBS_RUN_ON - {"turn"}):
                return "first", sides[0]
    return None


def _references(words: list[str]) -> list[str]:
    """A turn described in one sentence and then referred to ("the first right is a dead end, so skip it and take
    the next right"; "there's a left coming up. ignore it."; "there'll be a road on your left. take it."): "it" /
    "that (one)" after skip, ignore, miss, pass or take is the turn described, and the describing sentence, which
    gives no direction itself, is left out."""
    units: list[list[str]] = [[]]
    for w in words:
        units[-1].append(w)
        if w in _SENTENCE_ENDS or w == "so" and len(units[-1]) > 1 and units[-1][-2] == ",":
            units.append([])
    described = [_description(u) for u in units]
    if not any(described):
        return words
    out: list[str] = []
    last = None
    for u, d in zip(units, described):
        if d is not None:
            last = d
            continue
        for k, w in enumerate(u):
            if (w in ORDINAL_WORDS[1:] and out[-1:] == ["the"] and last is not None
                    and not set(u[k + 1 : k + 2]) & {"left", "right", "one", "turn", "turning", "junction"}):
                out += [w, last[1]]  # "the first left is a dead end, so take the second": the second left
                continue
            if w in ("it", "that") and out and out[-1] in _REFER_VERBS and last is not None:
                out += ["the", last[0], last[1]]
                continue
            if w == "one" and out[-1:] == ["that"] and len(out) > 1 and out[-2] in _REFER_VERBS and last:
                out[-1:] = ["the", last[0], last[1]]
                continue
            out.append(w)
    return out if len(out) > 0 else words


_PLACE_FIRST_HINTS = frozenset({"at", "in", "on", "by", *ORDINAL_WORDS})
#: what opens a clause that may begin with its place ("at the second lights, turn left")
_PLACE_FIRST_OPEN = frozenset({",", ".", ";", "!", "?", ":", "and", "then", "so"})
#: words of the place named first: an ordinal, "one", a junction or signal noun phrase
_PLACE_FIRST_WORDS = frozenset({"one", "set", "sets", "of", "traffic", "lights", "light", "signal", "signals", "stop",
                                "red", "stoplight", "stoplights", "junction", "junctions", "intersection",
                                "intersections", "crossroads", "crossroad", "crossing", "corner", "cross", "street",
                                "four", "way", "t", "number"})
_PLACE_FIRST_SUBJECT = frozenset({"you", "we", "then", "please"})
#: an action that goes on past its own place (a connective, another place or an ordinal) is not moved
_PLACE_FIRST_NOT_IN_ACTION = frozenset({"at", "in", "then", "and", "after", "afterwards", "followed", "post", "once",
                                        "before", "but", "when", "the", "next", *ORDINAL_WORDS})
#: the nouns that make "first crossroads, straight over" a place named first (without "at")
_PLACE_FIRST_NOUNS = frozenset({"lights", "light", "signal", "signals", "stoplight", "set", "sets", "junction",
                                "intersection", "crossroads", "crossroad", "crossing", "corner"})
_PLACE_FIRST_VERBS = frozenset({"turn", "take", "make", "hang", "go", "head", "bear", "veer", "steer", "swing", "drive",
                                "keep", "carry", "continue", "stay", "don't"})
#: what may follow the place named first: a pause, a subject or the action
_PLACE_FIRST_NEXT = _PLACE_FIRST_VERBS | {",", "you", "we", "then", "please", "left", "right", "straight", "just", "do",
                                          "get", "grab", "pick", "turn"}


def _place_first(words: list[str]) -> list[str]:
    """A clause that names its place first and then what to do there ("at the first lights, go straight. at the
    second lights, turn left"; "pass two red lights, and at the third, turn right"; non-native "in the third you
    turn right"; "first crossroads, straight over. second crossroads, left.") is said the other way round ("go
    straight at the first lights. turn left at the second lights"), which convention 3 counts: the place with an
    ordinal after places of its kind passed is counted on from them. Only where the place has an ordinal and the
    action, up to the clause's end, names a side or goes straight."""
    out = list(words)
    i = 0
    while i < len(out) - 3:
        w = out[i]
        moved = _place_first_at(out, i) if w in _PLACE_FIRST_HINTS or w == "the" else 0
        i = moved if moved else i + 1
    return out


def _place_first_at(out: list[str], i: int) -> int:
    """:func:`_place_first` of the clause that may start at ``out[i]``: rewrites ``out`` in place and returns the
    index after the rewritten clause, or 0 where it is not such a clause."""
    w = out[i]
    bare = (not i or out[i - 1] in _SENTENCE_OPEN) and (
        w in ORDINAL_WORDS or w == "the" and out[i + 1] in ORDINAL_WORDS)
    if not bare and (w not in ("at", "in", "on", "by") or (i and out[i - 1] not in _PLACE_FIRST_OPEN)):
        return 0
    s0 = i + (not bare)  # where the place begins: "the second lights", "the next lights", "the crossing"
    t = s0 + (out[s0] == "the")
    if t >= len(out):
        return 0
    ordinal = out[t] in ORDINAL_WORDS
    if not (ordinal or out[t] == "next" or w in ("on", "by") and t > s0):
        return 0
    k = t + (ordinal or out[t] == "next")
    noun_at = k
    while k < len(out) and out[k] in _PLACE_FIRST_WORDS:
        k += 1
    place = out[s0:k]
    if "number" in place or not ordinal and k == noun_at:
        return 0
    after = out[k] if k < len(out) else ""
    if after not in _PLACE_FIRST_NEXT:
        return 0  # "at the 3rd crner turn right": a word the place phrase does not know (a typo) is not moved
    if ordinal and out[t] != "first":
        # "at the second lights" counts on only from "the first" / "one" named before ("there are four sets of lights;
        # at the fourth, ..." from the four counted)
        n = ORDINAL_WORDS.index(out[t])
        if not {ORDINAL_WORDS[n - 1], COUNT_WORDS[n - 1], COUNT_WORDS[n]} & set(out[max(0, i - 16) : i]):
            return 0
    if bare and not (set(place) & _PLACE_FIRST_NOUNS and after == ","):
        return 0  # "first left, then right": no place
    if w == "in" and not (after == "," or after in _PLACE_FIRST_SUBJECT | _PLACE_FIRST_VERBS):
        return 0  # "in the second street": not a place named first
    a = k + (after == ",")
    e = a
    while e < len(out) and out[e] not in _PAUSES:
        e += 1
    action = out[a:e]
    lone = action in (["left"], ["right"]) or action[:1] == ["straight"]
    if not ordinal and not lone or w in ("on", "by") and not (lone and set(place) & _PLACE_FIRST_NOUNS):
        return 0  # without an ordinal, and after "on" / "by", only a place followed by its side alone is moved
    if (bare or w in ("at", "on", "by")) and lone:
        action = ["go", *action] if action[:1] == ["straight"] else ["turn", *action]  # "second crossroads, left"
    if (not {x for x in action if x in _PLACE_FIRST_VERBS} or not {"left", "right", "straight", "through"} & set(action)
            or len(action) > 5 or set(action) & _PLACE_FIRST_NOT_IN_ACTION):
        return 0
    out[i:e] = [*action, "at", *place]
    return i + len(action) + 1 + len(place)


_ORDINALS_NEXT = frozenset(ORDINAL_WORDS) | {"next"}
_NOT_SIGNAL_PLACES = frozenset({"junction", "junctions", "intersection", "intersections", "crossroads", "crossroad",
                                "crossing", "crossings", "corner", "corners", "way", "ways", "street", "streets", "road",
                                "roads", "turns", "turnings", "lefts", "rights", "exit", "exits", "opportunity"})


def _bare_ordinal_signal(words: list[str]) -> list[str]:
    """"drive through the first lights without turning, then left at the second", "don't turn right at the first
    lights ... right at the second": "at the <ordinal>" with no noun after signals were the place named last is at
    the <ordinal> lights (the model alone reads the bare ordinal as a junction)."""
    out: list[str] = []
    last_place = None
    n = len(words)
    for i, w in enumerate(words):
        out.append(w)
        if w in _SIGNAL_WORDS:
            # only signals named one by one ("the first lights"); after a count ("pass three stop lights and turn left
            # at the fourth") the bare ordinal already reads as the signals counted
            counted = any(x in COUNT_WORDS for x in out[-5:-1])
            last_place = "junction" if counted else "signal"
        elif w in _NOT_SIGNAL_PLACES or w in ("left", "right") and i and words[i - 1] in _ORDINALS_NEXT:
            last_place = "junction"  # "pass the first left and the second left, go left at the third": lefts
        if (w in ORDINAL_WORDS and last_place == "signal" and out[-2:-1] == ["the"] and out[-3:-2] == ["at"]
                and (i + 1 == n or words[i + 1] in _CLAUSE_OPEN)):
            out.append("lights")
    return out


def _not_the_other(words: list[str]) -> list[str]:
    """"take the third left, not the second (left / one)": a trailing "not" naming another ordinal of the side just
    taken adds nothing (convention 3); it is left out."""
    out = list(words)
    i = 1
    while i < len(out) - 1:
        if out[i] != "not" or out[i - 1] != ",":
            i += 1
            continue
        j = i + 1 + (out[i + 1] == "the")
        if j >= len(out) or out[j] not in ORDINAL_WORDS:
            i += 1
            continue
        k = j + 1
        side = None
        if k < len(out) and out[k] in ("left", "right", "one"):
            side = out[k] if out[k] != "one" else None
            k += 1
        if k < len(out) and out[k] not in _CLAUSE_OPEN:
            i += 1
            continue
        c = i - 1
        while c > 0 and out[c - 1] not in _CLAUSE_OPEN:
            c -= 1
        clause = out[c : i - 1]
        sides = [w for w in clause if w in ("left", "right")]
        if not (set(clause) & _ORDINAL_SET and sides) or (side and side != sides[-1]):
            i += 1
            continue
        del out[i - 1 : k]
        i -= 1
    return out


_SET_AFTER = frozenset(ORDINAL_WORDS) | {"next", "following", "last", "same", "other"}


def _sets(words: list[str]) -> list[str]:
    """"left at the fourth set", "on to the next set": a set of lights (the only "set" a route has)."""
    out: list[str] = []
    for i, w in enumerate(words):
        out.append(w)
        if i and words[i + 1 : i + 2] != ["of"] and (w == "set" and words[i - 1] in _SET_AFTER
                                                     or w == "sets" and words[i - 1] in COUNT_WORDS):
            out += ["of", "lights"]  # "left at the fourth set", "go through five sets and turn left at the sixth"
    return out


#: where a turn at a place ends and a side begins the next one, unpunctuated ("right at the lights left at the
#: lights"): the place, then a side followed by one of _RUN_ON_NEXT (or nothing)
_RUN_ON_PLACES = frozenset({"lights", "light", "signal", "signals", "stoplight", "junction", "intersection",
                            "crossroads", "crossroad", "corner"})
_RUN_ON_NEXT = frozenset({"at", "then", "and", ",", ".", "onto", "into"})


_AGAIN_AFTER = frozenset({",", "and", "then"})
_TURN_VERBS_RUN_ON = frozenset({"turn", "take", "make", "hang", "go", "head", "bear", "veer", "steer", "swing"})
_ADVERB_PLACE = frozenset({"it's", "is", "be", "it", "that's", "there", "you're"})


_NOT_A_TURN = frozenset({"straight", "through", "past", "cross", "don't", "not", "without", "pass", "skip", "ignore",
                         "miss", "forward", "ahead", "on"})


def _turned(out: list[str]) -> bool:
    """Whether the clause before the sequencing words at the end of ``out`` was a turn (not "go straight at the
    junction", before "and again at the one after")."""
    j = len(out)
    while j and out[j - 1] in _AGAIN_AFTER:
        j -= 1
    k = j
    while k and out[k - 1] not in _AGAIN_AFTER | {".", ";", "!", "?", ":"}:
        k -= 1
    clause = out[k:j]
    return any(w in ("left", "right") for w in clause) and not _NOT_A_TURN.intersection(clause)


_ADVERB_AFTER = frozenset({"after", "before", "away", "now", "there", "here", "behind", "ahead", "next", "in", "at",
                           "by", "opposite"})
#: "it's right after / across from / opposite / next to ...": "right" says where, exactly
_RIGHT_ADVERB_OF = frozenset({"after", "before", "across", "opposite", "next", "by", "beside", "behind", "past"})
_SKIP_VERBS = frozenset({"skip", "ignore", "miss", "pass", "don't"})


_PLACE_NOUNS_ANY = _RUN_ON_PLACES | _SIGNAL_WORDS | {"turn", "turns", "turning", "turnings", "street", "road", "corner",
                                                    "crossing", "exit", "lefts", "rights", "way", "opportunity", "chance",
                                                    "junctions", "intersections", "crossings", "corners"}


_NOUN_AFTER = frozenset(ORDINAL_WORDS) | {"the", "a", "next", "your", "two", "three"}


def _last_place_noun(out: list[str]) -> str | None:
    """The last noun of a place or turn in ``out`` ("the first left" names a turn; "turn left" does not)."""
    for k in range(len(out) - 1, -1, -1):
        w = out[k]
        noun_before = k and out[k - 1] in _NOUN_AFTER
        if w in ("turn", "turning"):
            if noun_before or k and out[k - 1] in ("left", "right", "hand"):
                return w  # "the next turn", "a left turn", "right hand turn" (not "you turn left")
        elif w in ("turns", "turnings"):
            return w
        elif w in _PLACE_NOUNS_ANY:
            return w
        elif w in ("left", "right") and noun_before:
            return w
    return None


def _continues_list(out: list[str], words: list[str], i: int) -> bool:
    """Whether ``words[i:]`` ("skip the second right", "don't take the second left") goes on with the ordinals of
    the skip that ends ``out`` ("skip the first right,"): the same verb, side and the next ordinal."""
    def ordinal_side(ws):
        ords = [w for w in ws if w in ORDINAL_WORDS]
        sides = [w for w in ws if w in ("left", "right")]
        return (ORDINAL_WORDS.index(ords[-1]) if ords else None), (sides[-1] if sides else None)

    k = len(out) - 1
    while k and out[k - 1] not in _SENTENCE_ENDS | {",", "then", "and"}:
        k -= 1
    before = out[k : len(out) - 1]
    if not before or before[0] != words[i]:
        return False
    j = i + 1
    while j < len(words) and words[j] not in _SENTENCE_ENDS | {",", "then", "and"}:
        j += 1
    (o1, s1), (o2, s2) = ordinal_side(before), ordinal_side(words[i:j])
    return o1 is not None and o2 == o1 + 1 and s1 is not None and s1 == s2


def _straight_before(out: list[str]) -> bool:
    """Whether the clause before the "and" that ends ``out`` goes straight through a place and names no side."""
    k = len(out) - 1
    while k and out[k - 1] not in _AGAIN_AFTER | {".", ";", "!", "?", ":"}:
        k -= 1
    clause = out[k : len(out) - 1]
    return bool({"straight", "through"} & set(clause)) and not {"left", "right"} & set(clause)


def _bare_place_after(words: list[str], i: int) -> bool:
    """Whether ``words[i:]`` ("at the next junction, then ...") names a place and nothing else before the clause
    ends with "then" or a full stop (not "at the lights, don't turn left", which says what to do there)."""
    j = i + 1
    while j < len(words) and words[j] not in _AGAIN_AFTER | {".", ";", "!", "?", ":"}:
        j += 1
    piece = words[i + 1 : j]
    ends = j >= len(words) or words[j] in (".", "then", ";", "!") or words[j : j + 2] == [",", "then"]
    return ends and bool(set(piece) & _RUN_ON_PLACES) and not set(piece) & ({"left", "right"} | _TURN_VERBS_RUN_ON)


def _side_after_place(words: list[str], i: int) -> bool:
    """Whether "right" at ``words[i]``, before "after the (next) <signal or junction>", is the turn's side: the clause
    names no other side, and no side follows the place before "then" or "and" ("right after the lights, turn left",
    "right after the lights there's a left": "right" is "just")."""
    j = i + 2 + (words[i + 2 : i + 3] == ["the"])
    j += words[j : j + 1] in (["next"], ["first"])
    k = j
    while k < len(words) and words[k] in _PLACE_FIRST_WORDS and words[k] != "one":
        k += 1
    if k == j or not set(words[j:k]) & (_SIGNAL_WORDS | _RUN_ON_PLACES):
        return False
    for w in words[k:]:  # a side after the place before "then" / "and": "right after the lights, turn left",
        if w in ("then", "and") or w in _SENTENCE_ENDS:  # "right after the lights there's a left"
            return True
        if w in ("left", "right"):
            return False
    return True


def _run_on(words: list[str]) -> list[str]:
    """A comma between a turn at a place and the next turn where speech recognition left it out ("right at the
    lights left at the lights" = "right at the lights, left at the lights"), and between a side said twice ("so
    it's left left and then right": two turns); "and again at the next lights" after a turn names its side again
    ("left at the lights, and again at the next lights" = "..., and left again at the next lights", convention 9);
    "it's right in front of you" is "just in front", no side."""
    out: list[str] = []
    side = place = None
    drop = drop_here = drop_of_them = False
    for i, w in enumerate(words):
        nxt = words[i + 1] if i + 1 < len(words) else ""
        if w in ("left", "right"):
            if (w == "right" and nxt == "here" and words[i + 2 : i + 3] == [","] and not out
                    and words[i + 3 : i + 4] not in (["then"], ["and"]) and "right" in words[i + 3 :]):
                drop_here = True  # "right here, driver, i mean, turn right at this junction": an adverb, no side
                continue
            if out and out[-1] in _ADVERB_PLACE and nxt == "in" and words[i + 2 : i + 3] == ["front"]:
                out.append("just")
                continue
            if w == "right" and out and out[-1] in ("it's", "is", "it'll", "that's") and nxt in _RIGHT_ADVERB_OF and (
                    "left" in out or "right" in out):  # (a turn named before: "it's right after the lights" alone turns)
                out.append("just")  # "the second left, it's right after the gas station": just after, no side
                continue
            if w == "right" and out and out[-1] in ("left", "right") and nxt in ("after", "before"):
                out.append("just")  # "turn left right after the bridge": just after
                continue
            if w == "right" and nxt == "after" and (not out or out[-1] in ("then", "and", ",", ".", ";")) and \
                    _side_after_place(words, i):
                out.append("turn")  # "then right after the next lights": the side, after the lights (rule 2)
            if (out and out[-1] in _RUN_ON_PLACES and "at" in out[-4:] and (not nxt or nxt in _RUN_ON_NEXT)
                    or out and out[-1] in ("left", "right") and (len(out) < 2 or out[-2] not in ("the", "a"))
                    and not (w == "right" and nxt in _ADVERB_AFTER)):
                out.append(",")  # "left left right": three turns
            side = w
        elif w == "another" and side and (not nxt or nxt in _SENTENCE_ENDS | {",", "and", "then"}) and _turned(out):
            out += [w, side]  # "take a left, then another left, then another": another left
            continue
        elif w == "here" and drop_here:
            drop_here = False
            continue
        elif w == "again" and nxt == "at" and side and out and out[-1] in _AGAIN_AFTER and _turned(out):
            out.append(side)
        elif w == "at" and out and out[-1] == "and" and _straight_before(out) and _bare_place_after(words, i):
            out.append("straight")  # "go straight at the lights and at the next junction": straight at both
        elif (w == "the" and (nxt == "next" or nxt in _RUN_ON_PLACES) and out and out[-1] == "and" and "at" in out[-6:]
              and _straight_before(out) and _bare_place_after(words, i - 1)):
            out += ["straight", "at"]  # "straight on at the next junction and the next lights", "... and the lights"
        elif w in _TURN_VERBS_RUN_ON and out and out[-1] in _RUN_ON_PLACES and "through" in out[-4:]:
            out.append(",")  # "go through the lights turn left at the next junction": two directions
        elif w == "both" and out and out[-1] in ("through", "past") and place:
            out += ["two", _PLURAL.get(place, place)]  # "there are two sets of lights. go through both of them"
            drop_of_them = True
            continue
        elif drop_of_them and w in ("of", "them", "those"):
            continue
        elif w in ("them", "it", "those") and out and out[-1] in ("through", "past") and place:
            out += ["the", place]  # "you'll see some lights. go straight through them"
            continue
        elif (w == "," and nxt == "at" and out and out[-1] in ("left", "right")
              and (len(out) == 1 or out[-2] in _SENTENCE_ENDS | {","})):
            continue  # "left, at the signal": one direction
        elif w == "one" and out[-1:] == ["next"] and "at" in out[-3:] and _last_place_noun(out[:-2]) in _SIGNAL_WORDS:
            out.append(_last_place_noun(out[:-2]) or w)  # "at the lights turn left, and at the next one": the lights
            continue
        elif w in _SKIP_VERBS and out and out[-1] == "," and _continues_list(out, words, i):
            out[-1] = "and"  # "skip the first right, skip the second right too": one list (convention 10)
            drop = w == "don't"  # "don't take the first left, don't take the second left": "and the second left"
            continue
        elif drop and w in _TURN_VERBS_RUN_ON:
            drop = False
            continue
        drop = drop_of_them = False
        if w in _RUN_ON_PLACES:
            place = w
        out.append(w)
    return out


#: the number of an item in a list ("1) right at the lights 2) third left", "1. L at lights 2. 2nd R") is a pause
_LIST_MARK_RE = re.compile(r"(?:^|(?<=\s))\d{1,2}[.)](?=\s+[A-Za-z0-9])")
_ALNUM_VARIANTS = {"str8": "straight", "gr8": "great", "l8r": "later"}
_ALNUM_RE = re.compile(r"\b(?:" + "|".join(_ALNUM_VARIANTS) + r")\b")
#: words after which a number names the place ("crossroad number 3. Now ..."), not an item of a list
_NUMBERED = frozenset({"number", "no", "junction", "intersection", "crossroad", "crossroads", "crossing", "exit",
                       "street", "road", "way", "corner", "route", "avenue", "platform"})


_FRACTION_RE = re.compile(r"\b\d+\s?/\s?\d+\b")
#: brackets and slashes between words are pauses
_BRACKETS_RE = re.compile(r"[()\[\]]|(?<=\s)/(?=\s)|(?<=[A-Za-z])/(?=[A-Za-z0-9])")
#: a list numbered from one: "1. R at junction 2. L at lights", "(1) L at T (2) R at church"
_LIST_ONE_RE = re.compile(r"(?:^|(?<=[\s:]))\(?1[.)](?=\s)")
_LIST_ITEM_RE = re.compile(r"(?:^|(?<=[\s:,;]))\(?(\d{1,2})[.)](?=\s)")


def _numbered_list(text: str) -> str:
    """The item numbers of a list counted from one ("1. L at junction 2. R at junction 3. ..."), each the one after the
    last, are pauses wherever they stand ("junction 2." before "R" is item two, not junction number two); other
    numbers followed by "." or ")" as :func:`_list_mark` reads them."""
    nxt = 1
    out, last = [], 0
    for m in _LIST_ITEM_RE.finditer(text):
        if int(m.group(1)) == nxt:
            out += [text[last : m.start()], " , "]
            last = m.end()
            nxt += 1
    out.append(text[last:])
    if nxt <= 2:  # "1." alone: no list
        return _LIST_MARK_RE.sub(_list_mark, text)
    return "".join(out)


def _list_mark(m: re.Match) -> str:
    before = m.string[max(0, m.start() - 14) : m.start()].split()
    if m.group(0).endswith(")") or not before or before[-1].lower().strip(",") not in _NUMBERED:
        return " , "
    return m.group(0)


_DIGIT_WORDS = "zero|oh|one|two|three|four|five|six|seven|eight|nine"
_SPOKEN_DIGITS_RE = re.compile(rf"\b(?:{_DIGIT_WORDS})(?:-(?:{_DIGIT_WORDS}))+\b", re.I)
#: road numbers ("A4", "B14", "M25", "I-95", "US-101", "L560"), not a lone side letter with a count ("L2", "R3")
_ROAD_NUMBER_HINT = re.compile(r"[A-Z]-?\d")
_ROAD_NUMBER_RE = re.compile(r"(?<![\w-])(?:[A-KM-QS-Z]|[A-Z]{2,3})-?\d{1,4}[a-z]?(?![\w-])")
#: a break between the steps of pasted turn-by-turn directions: "->", ">", "»", "→", or a new line that starts a step
_STEP_BREAK_RE = re.compile(r"\s*(?:-+>|>+|\u00bb|\u2192)\s*|\s*\n\s*(?=[A-Z0-9(\u2022*-])")
#: a dash between words is a pause, as a comma ("the first right - wait, no, the first left")
_DASH_RE = re.compile(r"\s[-\u2013\u2014]+\s|\s?[\u2013\u2014]\s?")
#: what "after next" may follow: "the left after next" is the second left
_AFTER_NEXT_OF = frozenset({"left", "right", "one", "turn", "turning", "junction", "light", "lights", "signal"})


_PLURAL = {"light": "lights", "signal": "signals", "junction": "junctions", "intersection": "intersections",
           "crossing": "crossings", "corner": "corners", "set": "sets", "crossroad": "crossroads", "stoplight": "stoplights"}
_SINGULAR = {v: k for k, v in _PLURAL.items()}
_PASSED_PLACE = frozenset(_PLURAL) | frozenset(_PLURAL.values()) | {"traffic", "of"}
_CLAUSE_OPEN = frozenset({",", ".", ";", "!", "?", ":", "then", "and"})


def _after_the_nth(out: list[str], i: int) -> bool:
    """"after the second traffic light(,) turn left" at the start of a clause = "pass two traffic lights, turn left"
    (convention 2: the turn comes after the places passed; TNL TNL L), said as the directions that name it; rewrites
    ``out`` in place from ``i`` (the "after")."""
    if not (i == 0 or out[i - 1] in _CLAUSE_OPEN) or i + 2 >= len(out):
        return False
    if out[i + 1] in COUNT_WORDS[1:]:  # "after two signals, take left": pass two signals
        out.insert(i + 1, "the")
        out[i + 2] = ORDINAL_WORDS[COUNT_WORDS.index(out[i + 2])]
        if _after_the_nth(out, i):
            return True
        del out[i + 1]
        out[i + 1] = COUNT_WORDS[ORDINAL_WORDS.index(out[i + 1])]
        return False
    if out[i + 1 : i + 2] != ["the"] or i + 3 >= len(out):
        return False
    n = ORDINAL_WORDS.index(out[i + 2]) + 1 if out[i + 2] in ORDINAL_WORDS[1:] else 0
    j = i + 3
    while j < len(out) and out[j] in _PASSED_PLACE:
        j += 1
    place = out[i + 3 : j]
    if not n or not place or not set(place) & set(_PLURAL) | set(_PLURAL.values()):
        return False
    if place[0] == "set" or place[-1] not in _PLURAL:
        place = [_PLURAL.get(place[0], place[0])] + place[1:] if place[0] == "set" else place
    else:
        place = place[:-1] + [_PLURAL[place[-1]]]
    tail = out[j:]
    out[i:] = ["pass", COUNT_WORDS[n - 1], *place] + ([] if tail[:1] in ([","], ["."]) else [","]) + tail
    return True


_THEN_PIECE_ENDS = frozenset({".", "!", "?", ";", "and", "then"})


def _after_as_then(out: list[str], i: int) -> bool:
    """"take the second left and after the first right", "you go first right, after second left, after in the signal
    left": "after" opening a clause that is only a turn (an ordinal or "next", a side, maybe "at / in the signal")
    and ends the sentence or goes on to the next such clause is "then", as learners of English say it (not "turn left
    after the first right", nor "after the first right, turn left"); rewrites ``out`` in place."""
    if out[i - 1] not in (",", "and"):
        return False
    e = i + 1
    while e < len(out) and out[e] not in _CLAUSE_OPEN:
        e += 1
    piece = out[i + 1 : e]
    ends = e == len(out) or out[e] in _THEN_PIECE_ENDS or out[e] == "," and out[e + 1 : e + 2] in (
        ["after"], ["and"], ["then"])
    sides = [w for w in piece if w in ("left", "right")]
    allowed = {"the", "next", "on", "to", "in", "at", "signal", "light", "lights", "traffic", *ORDINAL_WORDS, "left",
               "right"}
    if not ends or len(sides) != 1 or piece[-1] not in ("left", "right") or not set(piece) <= allowed:
        return False
    piece = ["at" if w == "in" else w for w in piece if w not in ("on", "to")]
    out[i : e] = ["then", *piece]
    return True


_AFTER_THAT_PLACES = frozenset({"set", "lights", "light", "signal", "signals", "junction", "crossroads", "crossroad",
                                "intersection", "corner", "crossing"})


def _after_next(words: list[str]) -> list[str]:
    """"the left after next" and "the left after the first one" are "the second left"; "the one after (that)" is
    "the next one" (the one after the
    junction just named: "right at the next junction, then left at the one after" = R L)."""
    out = list(words)
    if out[0] == "after":
        _after_the_nth(out, 0)
    i = 1
    while i < len(out) - 1:
        if out[i] == "after" and _after_the_nth(out, i):
            i += 1
        elif out[i] == "after" and _after_as_then(out, i):
            i += 1
        elif (out[i] == "after" and out[i - 1] in _AFTER_THAT_PLACES and i > 1 and out[i - 2] == "the"
              and out[i + 1] in ("that", "this", "it", "them", "those")
              and (i + 2 == len(out) or out[i + 2] in _CLAUSE_OPEN)):
            out[i - 1 : i + 2] = ["next", out[i - 1]]  # "left at the set after that", "the lights after those"
        elif out[i] == "after" and out[i + 1] == "next" and out[i - 1] in _AFTER_NEXT_OF:
            out[i - 1 : i + 2] = ["second", out[i - 1]]
        elif out[i] == "after" and out[i - 1] in ("left", "right") and (
                out[i + 1 : i + 3] == ["first", "one"] or out[i + 1 : i + 4] == ["the", "first", "one"]):
            # "take right after first one": the second right (not "right after", immediately after)
            end = i + 3 if out[i + 1] == "first" else i + 4
            out[i - 1 : end] = ["second", out[i - 1]]
        elif out[i] == "after" and out[i - 1] == "one" and i > 1 and out[i - 2] == "the" and out[i + 1] == "which":
            out[i - 1 : i] = ["next", "one"]  # "right at the one after which ...": the next one, then on
            i += 1
        elif out[i] == "after" and out[i - 1] == "one" and i > 1 and out[i - 2] == "the":
            end = i + 2 if out[i + 1] in ("that", "this", "it") else i + 1
            out[i - 1 : end] = ["next", "one"]
        elif out[i] == "after" and out[i - 1] == "ones" and i > 1 and out[i - 2] == "the" and \
                _last_place_noun(out[: i - 2]) in _SIGNAL_WORDS:
            end = i + 2 if out[i + 1] in ("that", "this", "it", "them", "those") else i + 1
            out[i - 1 : end] = ["next", "lights"]  # "not the first lights, it's the ones after": the next lights
        i += 1
    if out[-2:] == ["one", "after"] and len(out) > 2 and out[-3] == "the":  # "... left at the one after"
        out[-2:] = ["next", "one"]
    if out[-2:] == ["ones", "after"] and len(out) > 2 and out[-3] == "the" and _last_place_noun(out[:-3]) in _SIGNAL_WORDS:
        out[-2:] = ["next", "lights"]
    return out


#: units of time: "drive for five minutes" travels, it counts no junction; "two minutes left" is time remaining
_TIME_UNITS = frozenset({"minute", "minutes", "min", "mins", "hour", "hours", "hr", "hrs", "secs", "seconds", "time"})


#: units of distance: "half a mile left to go" is distance remaining
_DISTANCE_UNITS = frozenset({"mile", "miles", "mi", "km", "kilometers", "kilometres", "meters", "yards", "yds", "yd",
                             "feet"})
_AFTER_REMAINING = frozenset({"to", "until", "till", "before", ".", ",", "!", "?", ";"})


def _durations(words: list[str]) -> list[str]:
    out = list(words)
    for i, w in enumerate(out):
        if i == 0 or w not in _TIME_UNITS and w not in _DISTANCE_UNITS:
            continue
        if out[i - 1] in COUNT_WORDS or out[i - 1] == NUM:
            out[i - 1] = NUM  # "in two km turn right", "two minutes": a distance or a time, not a count of turns
        if i + 1 < len(out) and out[i + 1] == "left" and (w in _TIME_UNITS or i + 2 == len(out)
                                                         or out[i + 2] in _AFTER_REMAINING) and not (
                i > 1 and out[i - 2] in ("after", "in")):  # "after 100 meters left": the turn, not distance remaining
            out[i + 1] = "remaining"
    return out


def _straight_away(words: list[str]) -> list[str]:
    """"straight away" is "immediately", not straight on."""
    out: list[str] = []
    for w in words:
        if w == "away" and out and out[-1] == "straight":
            out[-1] = "immediately"
        else:
            out.append(w)
    return out


def _damerau_at_most(a: str, b: str, k: int) -> bool:
    """True when the optimal-string-alignment distance between a and b is <= k (k in {1, 2})."""
    if abs(len(a) - len(b)) > k:
        return False
    n, m = len(a), len(b)
    prev2: list[int] | None = None
    prev = list(range(m + 1))
    for i in range(1, n + 1):
        cur = [i] + [0] * m
        for j in range(1, m + 1):
            cost = 0 if a[i - 1] == b[j - 1] else 1
            v = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost)
            if prev2 is not None and i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                v = min(v, prev2[j - 2] + 1)
            cur[j] = v
        if min(cur) > k:
            return False
        prev2, prev = prev, cur
    return prev[m] <= k


#: the words a typo after these stands for first (see :meth:`SpellFixer.fix`)
_IN_PHRASE: dict[str, tuple[str, ...]] = {"traffic": ("light", "lights", "signal", "signals"),
                                          "stop": ("light", "lights"), "red": ("light", "lights")}


class SpellFixer:
    """Maps unknown words to the most frequent known word within edit distance 1 (2 for long words).

    Only words of 4+ letters are corrected, and only towards words seen at least ``min_count`` times,
    so short function words and rare words are never "corrected" into something else."""

    def __init__(self, counts: Mapping[str, int], min_count: int = 3, known: Iterable[str] = ()):
        self.known = set(counts) | set(known)
        cands = [(w, c) for w, c in counts.items() if c >= min_count and w.isalpha() and len(w) >= 3]
        self._by_len: dict[int, list[tuple[str, int]]] = {}
        for w, c in sorted(cands, key=lambda x: (-x[1], x[0])):
            self._by_len.setdefault(len(w), []).append((w, c))
        self._cache: dict[str, str | None] = {}

    def fix(self, word: str, before: str | None = None) -> str | None:
        """The known word ``word`` stands for (itself if known), or None; ``before``, the word before it, settles
        a typo that is as close to several words where the phrase tells ("traffic ight" is "traffic light", not
        "traffic right" or "traffic eight")."""
        if word in self.known:
            return word
        if before in _IN_PHRASE and word.isalpha() and len(word) >= 3:
            hit = next((w for w in _IN_PHRASE[before] if _damerau_at_most(word, w, 1)), None)
            if hit is not None:
                return hit
        if word in self._cache:
            return self._cache[word]
        best = None
        if word.isalpha() and len(word) >= 4:
            k = 2 if len(word) >= 8 else 1
            for d in range(1, k + 1):
                # of the closest words: one with the same first letter (typos seldom hit it: "drrive" is "drive", not
                # "arrive"), then the most frequent (for the rule parser: its own words before other English words,
                # "frst" is "first", not "fast"), then one of the same length (a swap or a wrong letter: "hten" ->
                # "then", not "ten")
                hits = [(w[0] != word[0], -c, L != len(word), w) for L in range(len(word) - d, len(word) + d + 1)
                        for w, c in self._by_len.get(L, ()) if _damerau_at_most(word, w, d)]
                if hits:
                    best = min(hits)[3]
                    break
        self._cache[word] = best
        return best


#: spelled-out distances: "two hundred", "a hundred and fifty", "fifty" are one number, like "200"
_TENS = frozenset("twenty thirty forty fifty sixty seventy eighty ninety".split())
_HUNDREDS = frozenset({"hundred", "thousand"})


def spelled_numbers(words: list[str]) -> list[str]:
    """Spelled-out distances -> ``<num>``, as their digits are: "(a | one .. ten) hundred / thousand
    (and fifty)", "fifty". Counts ("two", "three") and ordinals are kept: they are junction counts."""
    out: list[str] = []
    for w in words:
        if w in _HUNDREDS:
            if out and (out[-1] in COUNT_WORDS or out[-1] in ("a", NUM)):
                out.pop()
            out.append(NUM)
        elif w in _TENS:
            if out[-2:-1] == [NUM] and out[-1] == "and":
                out.pop()
                continue  # "a hundred and fifty"
            if out and out[-1] == NUM:
                continue
            out.append(NUM)
        else:
            out.append(w)
    return out


def normalise(text: str, fixer: SpellFixer | None = None) -> list[str]:
    """The word list the model sees: :func:`split_words`, spelled-out distances as ``<num>``
    (:func:`spelled_numbers`), then typo repair against ``fixer``."""
    return normalise_split(split_words(text), fixer)


def normalise_split(split: list[str], fixer: SpellFixer | None = None) -> list[str]:
    """:func:`normalise` of a text whose :func:`split_words` is ``split`` (not changed)."""
    words = spelled_numbers(split)
    if fixer is None:
        return words
    fix = fixer.fix
    out: list[str] = []
    for w in words:
        f = fix(w, out[-1] if out else None) if w != NUM else w
        out.append(f if f is not None else UNK)
    return out


# noun phrases with one meaning for the encodings: every junction word is "junction", every traffic
# signal phrase "signal" (number is carried by the count and ordinal words, not by the noun); and "right away",
# an adverb that reads as a side
_CANON_PHRASES: tuple[tuple[tuple[str, ...], str], ...] = tuple(sorted((
    (("sets", "of", "traffic", "lights"), "signal"), (("set", "of", "traffic", "lights"), "signal"),
    (("sets", "of", "lights"), "signal"), (("set", "of", "lights"), "signal"),
    (("traffic", "lights"), "signal"), (("traffic", "light"), "signal"), (("traffic", "signals"), "signal"),
    (("traffic", "signal"), "signal"), (("signal", "lights"), "signal"), (("signal", "light"), "signal"),
    (("stop", "lights"), "signal"), (("stop", "light"), "signal"), (("red", "lights"), "signal"),
    (("red", "light"), "signal"), (("stoplights",), "signal"), (("stoplight",), "signal"),
    (("lights",), "signal"), (("light",), "signal"), (("signals",), "signal"), (("signal",), "signal"),
    (("cross", "streets"), "junction"), (("cross", "street"), "junction"), (("four", "way"), "junction"),
    (("four", "ways"), "junction"), (("t", "junction"), "junction"), (("t", "junctions"), "junction"),
    (("intersections",), "junction"), (("intersection",), "junction"), (("crossroads",), "junction"),
    (("crossroad",), "junction"), (("crossings",), "junction"), (("crossing",), "junction"),
    (("junctions",), "junction"), (("corners",), "junction"), (("corner",), "junction"),
    (("right", "away"), "immediately"),  # an adverb, not a side: "drive past three junctions right away"
), key=lambda x: -len(x[0])))


_CANON_BY_FIRST: dict[str, list[tuple[tuple[str, ...], str]]] = {}
for _phrase, _canon in _CANON_PHRASES:
    _CANON_BY_FIRST.setdefault(_phrase[0], []).append((_phrase, _canon))


#: every word that begins a junction or signal noun phrase (before :func:`canonicalise` or after it)
PLACE_WORDS: frozenset[str] = frozenset(p[0] for p, c in _CANON_PHRASES if c in ("junction", "signal")) | {"junction", "signal"}


def canonicalise(words: list[str]) -> list[str]:
    """Replace junction and signal noun phrases by "junction" / "signal", and "right away" by "immediately"
    (longest match first)."""
    out: list[str] = []
    i = 0
    n = len(words)
    while i < n:
        for phrase, canon in _CANON_BY_FIRST.get(words[i], ()):
            k = len(phrase)
            if k == 1 or tuple(words[i : i + k]) == phrase:
                out.append(canon)
                i += k
                break
        else:
            out.append(words[i])
            i += 1
    return out


#: "right, <one of these> ..." opens with a discourse word, not a turn ("right, you turn left out of the station";
#: "right, left, left" is a list): the rule parser and the clause reading both drop it
DISCOURSE_AFTER_RIGHT = frozenset({"so", "you", "ok", "okay", "well", "now", "listen", "here's", "this", "we", "i",
                                   "let's", "route"})

#: what may name the turn after "it's the second ..." ("it's the second right", "the first turning on the left")
_TURN_NOUNS = frozenset({"left", "right", "turn", "turning", "turnoff", "road", "street", "exit", "junction", "lefts",
                         "rights", "one", "set", "light", "lights", "signal", "intersection", "crossroads"})


def its_direction(words: list[str]) -> int:
    """"it's the second right", "it is the first turning on the left", "then it's the next left": "it's" naming
    a turn by its ordinal, which is a direction, not an arrival ("it's the third house on the right" is one). ->
    how many words the "it's" takes (1 or 2) where it is such a direction, else 0."""
    k = 1 if words[:1] == ["it's"] else 2 if words[:2] == ["it", "is"] else 0
    if not k:
        return 0
    rest = words[k:]
    if rest[:1] in (["the"], ["your"]):
        rest = rest[1:]
    if rest[:1] in (["left"], ["right"]) and words[k:k + 1] != ["the"]:
        return k  # "i think it's left twice", "it's right at the lights"
    if not rest or rest[0] not in ORDINAL_WORDS and rest[0] != "next":
        return 0
    return k if len(rest) > 1 and (rest[1] in _TURN_NOUNS or rest[1:3] in (["on", "the"], ["on", "your"])) else 0


def count_words(sentences: Iterable[list[str]]) -> dict[str, int]:
    counts: dict[str, int] = {}
    for s in sentences:
        for w in s:
            counts[w] = counts.get(w, 0) + 1
    return counts
