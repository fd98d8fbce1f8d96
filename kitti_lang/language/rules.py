"""A small rule-based reference parser with the token semantics of :mod:`kitti_lang.language.tokens`.

It is the baseline the seq2seq model is measured against, and the check that an instruction names a
behaviour at all. It works on the normalised word list (:mod:`kitti_lang.language.text`):

1. repair typos towards a keyword lexicon;
2. cut the instruction into clauses at punctuation and sequencing words (then, and, followed by, ...);
3. read each clause as one of: arrival/filler, a turn ("take the third right", "left at the second
   light"), a skip ("ignore the first two lefts", "don't turn left at the lights"), a straight-through
   ("cross two intersections", "go through the lights"), a travel phrase that sets the place of the
   next decision ("drive to the second signal and ..."), a correction ("..., not the first one"), or
   nothing;
4. expand the decisions into tokens with :func:`~kitti_lang.language.tokens.steps_to_tokens`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from kitti_lang.language.constructions import MAX_REPEAT
from kitti_lang.language.corpus import lexicon_words
from kitti_lang.language.repairs import corrections, question_tags
from kitti_lang.language.text import (COMMON_WORDS, COUNT_WORDS, DISCOURSE_AFTER_RIGHT, ORDINAL_WORDS, SpellFixer,
                                     its_direction, spelled_numbers, split_words)
from kitti_lang.language.tokens import Step, steps_to_tokens

ORDINAL = {w: i + 1 for i, w in enumerate(ORDINAL_WORDS)} | {"next": 1}
COUNT = {w: i + 1 for i, w in enumerate(COUNT_WORDS)} | {"couple": 2, "twice": 2}
SIDES = {"left": "L", "right": "R", "lefts": "L", "rights": "R"}
JUNCTION = {"junction", "junctions", "intersection", "intersections", "crossroad", "crossroads", "crossing",
            "crossings", "corner", "corners", "crossstreet", "crossstreets", "fourway", "fourways", "roundabout"}
SIGNAL = {"light", "lights", "signal", "signals", "stoplight", "stoplights", "signalized"}
SKIP = {"skip", "ignore", "pass", "miss", "avoid", "leave", "past", "bypass", "forget"}
NEG = {"don't", "not", "never", "dont"}
STRAIGHT = {"straight", "through", "across", "over", "cross", "forward"}
MOTION = {"go", "keep", "continue", "carry", "proceed", "drive", "stay", "move", "head", "going", "driving",
          "moving"}
FILLER = {"destination", "arrive", "arrived", "building", "shop", "place", "parking", "house", "home",
          "store", "office"}
TURN_VERBS = {"take", "turn", "make", "go", "head", "swing", "veer", "bear", "steer", "hang", "grab", "get",
              "do", "pick", "use", "hook", "exit", "enter", "into", "onto", "off"}
ADVERB_AFTER_RIGHT = {"away", "now", "there", "here", "after", "before", "behind", "ahead", "back"}
_PRONOUN = {"i", "we", "you", "he", "she", "they", "is", "was", "what's", "nothing", "anything", "have", "has"}

_LEXICON = (set(ORDINAL) | set(COUNT) | set(SIDES) | JUNCTION | SIGNAL | SKIP | STRAIGHT | FILLER | TURN_VERBS
            | {"then", "followed", "after", "afterwards", "finally", "lastly", "until", "till", "number", "again",
               "another", "ignore", "ahead", "continue", "follow", "traffic", "road", "end", "turns", "turning",
               "without", "don't", "available", "opportunity", "chance", "hand", "junction", "intersection",
               "which", "count", "last"})
#: typos are repaired towards the parser's own words first, then towards frequent English words ("drrive" is
#: "drive", which the parser does not need, not "arrive", which it does)
_FIXER = SpellFixer({w: 50 for w in COMMON_WORDS} | {w: 100 for w in _LEXICON}, known=COMMON_WORDS | lexicon_words())
_MERGE = {("four", "way"): "fourway", ("cross", "street"): "crossstreet", ("cross", "streets"): "crossstreets",
          ("stop", "light"): "stoplight", ("stop", "lights"): "stoplights", ("four", "ways"): "fourways"}
_MERGE_FIRST = {a for a, _ in _MERGE}
_DEST_START = {"destination", "see", "find"}


@dataclass
class ParseResult:
    tokens: tuple[str, ...]
    steps: list[Step] = field(default_factory=list)
    #: True when some clause named a behaviour word (a side, straight, a skip) even if nothing was decoded
    mentions_behaviour: bool = False


def _prepare(words: list[str]) -> list[str]:
    """Typo repair, compound nouns, and leading discourse words ("right, so", "ok")."""
    if not words:
        return []
    words = spelled_numbers(words)  # "in two hundred yards": a distance, not a count (as the model reads it)
    fix = _FIXER.fix
    fixed: list[str] = []
    for w in words:
        f = fix(w, fixed[-1] if fixed else None)
        fixed.append(f if f is not None else w)
    out: list[str] = []
    i, n = 0, len(fixed)
    while i < n:
        w = fixed[i]
        if w in _MERGE_FIRST and i + 1 < n and (w, fixed[i + 1]) in _MERGE:
            out.append(_MERGE[w, fixed[i + 1]])
            i += 2
            continue
        out.append(w)
        i += 1
    if out[:3] == ["right", ",", "so"] or out[:2] == ["right", "so"]:
        out = out[2:] if out[1] == "so" else out[3:]
    elif out[:2] == ["right", ","] and len(out) > 2 and out[2] in DISCOURSE_AFTER_RIGHT:
        out = out[2:]  # "right, you turn left out of the station": a discourse word
    if "by" in out:
        out = [("past" if w == "by" and i > 0 and out[i - 1] in ("drive", "go", "driving", "going") else w)
               for i, w in enumerate(out)]
    return _merge_ordinal_lists(out)


_LIST_NOUN = set(SIDES) | JUNCTION | SIGNAL | {"turn", "turns", "t", "hand", "traffic", "set", "sets", "of", "side",
                                               "road", "roads", "street", "streets", "turning", "turnings"}
_LIST_GLUE = {",", "and", "the"}
_PASSING = SKIP | NEG | STRAIGHT | {"through", "past", "by"}


def _noun_at(words: list[str], i: int) -> list[str]:
    j = i
    while j < len(words) and words[j] in _LIST_NOUN and j - i < 4:
        j += 1
    return words[i:j]


def _plural(noun: list[str]) -> list[str]:
    if not noun:
        return noun
    last = noun[-1]
    if last in ("left", "right", "turn", "turning", "road", "street", "junction", "intersection", "crossroad",
                "crossing", "corner", "light", "signal", "stoplight"):
        last += "s"
    return noun[:-1] + [last]


def _merge_ordinal_lists(words: list[str]) -> list[str]:
    """After a passing word, "the first left and the second left" / "the first, second and third
    junctions" -> "the first two lefts" / "the first three junctions" (what is passed is one skip)."""
    out: list[str] = []
    i = 0
    while i < len(words):
        if words[i] != "first" or not set(out[-4:]) & _PASSING:
            out.append(words[i])
            i += 1
            continue
        noun = _noun_at(words, i + 1)
        j, count = i + 1 + len(noun), 1
        while True:
            k = j
            while k < len(words) and words[k] in _LIST_GLUE:
                k += 1
            if k == j or k >= len(words) or ORDINAL.get(words[k]) != count + 1 or words[k] == "next":
                break
            nxt = _noun_at(words, k + 1)
            if noun and nxt and nxt != noun:
                break
            noun = noun or nxt
            count += 1
            j = k + 1 + len(nxt) + (1 if k + 1 + len(nxt) < len(words) and words[k + 1 + len(nxt)] == "one" else 0)
        if count == 1:
            out.append(words[i])
            i += 1
            continue
        out += ["first", COUNT_WORDS[count - 1]] + _plural(noun)
        i = j
    return out


def _side_at(words: list[str], i: int) -> str | None:
    """The side named by words[i], or None when it is not a direction ("right away", "we left")."""
    w = words[i]
    if w not in SIDES:
        return None
    prev = words[i - 1] if i > 0 else ""
    nxt = words[i + 1] if i + 1 < len(words) else ""
    if w.startswith("left") and prev in _PRONOUN and (
            prev not in ("you", "u") or nxt not in ("at", "onto", "into", "on", "", ",", ".", "then", "and", "twice",
                                                   "again", "turn") and not (nxt in COUNT and words[i + 2 : i + 3] == ["times"])):
        return None
    if w.startswith("left") and nxt in ("over", "behind", "early", "my", "your", "his", "her", "our", "their", "it"):
        return None  # "we left early", "left my phone in the car"
    if nxt in ("lane", "lanes") or nxt == "?":
        return None  # "the left lane is closed"; "the second left, right?"
    if w == "right":
        if prev in ("the", "is", "this", "that") and nxt in ("car", "way", "place", "direction", "answer", "address"):
            return None
        if prev in ("all", "that's", "you're", "exactly"):
            return None
        if nxt in ADVERB_AFTER_RIGHT and (prev in SIDES or prev not in TURN_VERBS | {"a", "the", "to", "your"} | set(ORDINAL)):
            return None
    return SIDES[w]


#: "next" before one of these (or a turning verb) starts a direction: "and next follow this road"
_NEXT_VERBS = frozenset({"drive", "keep", "continue", "follow", "carry", "proceed", "pass", "cross", "skip", "ignore",
                         "stay", "move", "miss", "avoid"})
#: a verb that starts a new direction where the clause before it is whole (a verb and a side) and ends with a side
#: or one of _RUN_ON_END, unpunctuated
_RUN_ON_VERBS = frozenset({"turn", "take", "veer", "steer", "head", "make", "hang", "grab", "go", "bear", "swing",
                           "drive", "pass", "cross", "ignore", "skip", "keep", "continue", "follow", "carry"})
_RUN_ON_END = frozenset(JUNCTION | SIGNAL | {"ahead", "there", "here", "lefts", "rights", "corner", "road", "street",
                                             "opportunity", "chance", "one"})
_CUT_ALWAYS = frozenset({",", ".", ";", "!", "?", ":", "&", "and", "then", "afterwards", "finally", "lastly", "later"})


def _clauses(words: list[str]) -> list[list[str]]:
    out: list[list[str]] = []
    cur: list[str] = []
    i = 0
    while i < len(words):
        w = words[i]
        nxt = words[i + 1] if i + 1 < len(words) else ""
        cut, skip, keep = False, 1, False
        if w in _CUT_ALWAYS:
            cut = True
        elif w == "followed":
            cut, skip = True, 2 if nxt == "by" else 1
        elif w == "but":
            cut, keep = True, True
        elif w in ("after", "post") and nxt in ("that", "which", "this"):
            cut, skip = True, 2
        elif w in ("turn", "take", "veer", "steer", "head", "pick", "make", "hang", "grab", "go", "bear", "swing") and cur and \
                set(cur) & (NEG | SKIP) and (set(cur) & (JUNCTION | SIGNAL | set(SIDES))) and \
                cur[-1] not in set(SIDES) | NEG | {"to", "you", "the", "a"}:
            cut, keep = True, True  # "don't turn at the first lights turn right at the second one"
        elif w in _RUN_ON_VERBS and len(cur) >= 2 and (cur[-1] in _RUN_ON_END or w != "turn" and cur[-1] in SIDES) \
                and set(cur) & set(SIDES) and set(cur) & _RUN_ON_VERBS and not (w == "turn" and cur[-1] in SIDES):
            cut, keep = True, True  # unpunctuated: "steer left drive past three lefts", "right at the light carry on"
        elif w == "next" and (nxt == "," or nxt in TURN_VERBS or nxt in _NEXT_VERBS
                              or nxt == "after" and i + 2 < len(words) and words[i + 2] in ("the", "that")) and \
                (not cur or cur[-1] not in ("the", "at", "a", "your")):
            cut = True
        elif w == "once" and nxt in ("that's", "you've", "done"):
            cut = True
        elif w == "park" and cur and nxt in ("on", "at", "in", "by", "outside", "here", "there", "near", "next"):
            cut, keep = True, True  # "... right at the red light park on the left": the arrival is its own clause
        elif w == "from" and nxt in ("there", "here"):
            cut, skip = True, 2
        elif w in ("the", "your", "our", "my") and nxt in ("destination", "place", "building") or w in ("you'll", "it's") and nxt in _DEST_START | {"the"}:
            cut, keep = True, True
        if cut:
            if cur:
                out.append(cur)
            cur = [w] if keep else []
            i += skip
            continue
        cur.append(w)
        i += 1
    if cur:
        out.append(cur)
    return out


def _ordinal(ws: list[str]) -> int | None:
    """The ordinal of a turn clause: 'second', 'number three', 'after the next one' (= 2)."""
    best = None
    for i, w in enumerate(ws):
        if w in ORDINAL:
            # "the first two lefts" is a count, not an ordinal
            if w == "first" and i + 1 < len(ws) and ws[i + 1] in COUNT and ws[i + 1] != "one":
                continue
            v = ORDINAL[w]
            after = (i > 0 and ws[i - 1] == "after") or (i >= 2 and ws[i - 2 : i] == ["after", "the"])
            if w == "next" and after and i + 1 < len(ws) and ws[i + 1] in JUNCTION | SIGNAL | {"set"} and best is not None:
                continue  # "the first left after the next lights": the place the turn comes after, not "after next"
            if w == "next" and after:
                v = 2  # "the left after the next one", "the light after next"
            if w == "first" and i >= 2 and ws[i - 1] == "the" and ws[i - 2] == "after":
                v = 2  # "the left after the first one"
            if w == "first" and i >= 1 and ws[i - 1] == "not" and "but" not in ws:
                continue
            best = v if best is None else max(best, v)
        elif w in ("number", "count") and i + 1 < len(ws) and ws[i + 1] in COUNT:
            best = COUNT[ws[i + 1]]
        elif w in ("number", "count") and ws[i + 1 : i + 3] == ["a", "couple"]:
            best = 2
    return best


def _after_place(ws: list[str]) -> tuple[int, bool, int] | None:
    """'after the (Nth) lights / junction', 'once you cross the junction' in a turn clause: (where the phrase
    begins, signal, count)."""
    for i, w in enumerate(ws):
        crossed = w in ("cross", "pass", "through") and i > 0 and ws[i - 1] in ("you", "you've", "we")
        if (w in ("after", "past") or crossed) and i + 1 < len(ws):  # "... once you cross the junction, veer right"
            rest = ws[i + 1 : i + 6]
            if "one" in rest:
                return None
            if any(x in SIGNAL for x in rest):
                n = _ordinal(rest) or 1
                return i, True, n
            if any(x in JUNCTION for x in rest):
                n = _ordinal(rest) or 1
                return i, False, n
    return None


def _is_travel(ws: list[str]) -> bool:
    """'drive until the junction', 'keep going till the lights', 'go to the end of the road' (not 'when you
    reach the junction', which names where the next decision is made)."""
    for i, w in enumerate(ws):
        if w in ("until", "till", "towards", "toward", "end", "ends"):
            return True
        if w in ("to", "up") and i > 0 and ws[i - 1] in ("head", "drive", "go", "continue", "proceed", "up", "get",
                                                          "come", "driving", "going", "road", "way", "along"):
            if ws[i - 1] in ("get", "come") and "straight" in ws:
                return False
            return True
    return False


def _skips_something(ws: list[str], i: int) -> bool:
    """'pass two lefts' / 'go past the lights' skip; 'past the church take the first right' does not."""
    for w in ws[i + 1 :]:
        if w in SIDES or w in JUNCTION or w in SIGNAL or (w in COUNT and w != "one"):
            return True
        if w in TURN_VERBS and w not in ("into", "onto", "off"):
            return False
    return False


def _is_filler(ws: list[str], sides) -> bool:
    if ws[:1] in (["the"], ["your"], ["our"], ["my"]) and {"is", "will"} & set(ws[2:4]) and not set(ws) & TURN_VERBS \
            and not set(ws[1:3]) & (set(ORDINAL) | set(SIDES)):
        return True  # "the hotel is (will be) just past the bakery on the left": where the goal is, not a direction
    if "destination" in ws or ws[:2] in (["you'll", "see"], ["you'll", "find"], ["it's", "on"], ["it's", "the"],
                                         ["we're", "the"], ["i'm", "the"]) or ws[:3] in (["we", "are", "the"],
                                                                                          ["i", "am", "the"]):
        return True
    wset = set(ws)
    if (ws[0] in ("park", "stop", "pull") or ws[:2] == ["and", "park"]) and not wset & {"take", "turn"}:
        return True
    if wset & FILLER and not wset & {"take", "turn", "first", "second", "third", "junction", "intersection"} \
            and all(i >= 2 and ws[i - 2] in ("on", "to") and ws[i - 1] in ("the", "your", "my", "our") for i, _ in sides):
        return True  # "my house is on the right" (not "a left at the post office": a side said as a direction)
    # "... on the right" with no verb of turning, skipping or counting
    if sides and "on" in ws and not wset & _ACTION_WORDS and _ordinal(ws) is None:
        return True
    return False


_ACTION_WORDS = TURN_VERBS | SKIP | STRAIGHT | set(COUNT) | {"turns", "turn"}


def _skip_count(ws: list[str]) -> int:
    for w in ws:
        if w in COUNT and COUNT[w] > 1:
            return COUNT[w]
    return 1


def _repeat_count(ws: list[str]) -> int:
    """How many times a turn clause's turn is made: "twice", "three times", "take two lefts", "at the
    next two lights", "at each of the next three junctions" (1 when none). Counts after "number" are
    ordinals and counts after "after" / "past" name junctions passed before the turn."""
    for i, w in enumerate(ws):
        if w == "twice":
            return 2
        prev = ws[i - 1] if i > 0 else ""
        if w in COUNT and COUNT[w] > 1 and prev not in ("number", "count", "after", "past"):
            if w == "couple" and prev == "a":
                return 2
            return COUNT[w] if COUNT[w] <= MAX_REPEAT else 1  # "ten times" is a typo ("tehn" -> "ten")
    return 1


class _Parser:
    """The state of one instruction's parse: the decisions so far, and what the next clause may refer to."""

    def __init__(self):
        self.steps: list[Step] = []
        self.mentions = False
        self.bare_straight = False
        self.pending: dict | None = None  # place named by a travel/"at the ..." clause, for the next decision
        self.last_skip: tuple[str | None, bool, int] | None = None  # (side, signal, count) of the previous skip

    def last_signal(self) -> bool:
        return self.steps[-1].signal if self.steps else False

    def clause(self, ws: list[str]) -> None:
        ws = ws[its_direction(ws):]  # "it's the second right": the turn
        sides = [(i, s) for i, w in enumerate(ws) if w in SIDES and (s := _side_at(ws, i)) is not None]
        if ws in (["next"], ["first"], ["now"], ["ok"]) or not set(ws) - _DISCOURSE or _is_filler(ws, sides):
            return
        if "straight" in ws or sides or set(ws) & SKIP or "without" in ws:
            self.mentions = True
        c = _Clause(ws, sides)
        if "without" in ws and (c.place or "straight" in ws or set(ws) & (STRAIGHT | MOTION)):
            self.without(c)
        elif sides and c.neg_pos < sides[0][0]:
            self.skip(c)
        elif sides and self.continues_pass_list(c):
            return
        elif sides:
            self.turn(c)
        else:
            self.sideless(c)

    def without(self, c: "_Clause") -> None:
        """"go through the next two junctions without turning (right)": straight steps."""
        ws = c.ws
        w = ws.index("without")
        side = next((s for i, s in c.sides if i > w), None)
        signal = c.sig or (self.pending is not None and self.pending["signal"])
        k = _skip_count(ws)
        self.steps.append(Step("straight", side, k, signal))
        self.last_skip, self.pending = self._skipped(side, signal, k), None

    def _skipped(self, side: str | None, signal: bool, k: int) -> tuple[str | None, bool, int]:
        """The skip record after passing ``k`` more junctions: counted on from the skip before it when nothing but
        skips of the same kind came between ("skip the first left. skip the next left too. turn at the third
        left" = NL NL L: ordinals after skips count from the start, convention 3)."""
        ls = self.last_skip
        if ls is not None and ls[1] == signal and ls[0] == side:  # the same side named (or none, both times)
            return (side, signal, ls[2] + k)
        return (side, signal, k)

    def continues_pass_list(self, c: "_Clause") -> bool:
        """"go past the first left, the second left, and turn at the third": a verbless "the second left"
        right after a skip of the first one extends that skip."""
        ws, ls = c.ws, self.last_skip
        if ls is None or ls[0] is None or set(ws) & (TURN_VERBS | MOTION | {"turn", "at"}) or c.n is None:
            return False
        if c.sides[0][1] != ls[0] or c.n != ls[2] + 1 or not self.steps or self.steps[-1].kind != "straight":
            return False
        prev = self.steps[-1]
        self.steps[-1] = Step("straight", prev.side, prev.skips + 1, prev.signal)
        self.last_skip = (ls[0], ls[1], ls[2] + 1)
        return True

    def skip(self, c: "_Clause") -> None:
        """A skip: "ignore the first two lefts", "don't turn left at the lights", "not right"."""
        ws, side = c.ws, c.sides[0][1]
        if len(ws) <= 3 and ws[0] == "not" and self.steps and self.steps[-1].kind == "straight":
            prev = self.steps[-1]
            self.steps[-1] = Step("straight", side, prev.skips, prev.signal)  # "go straight at the light, not right"
            return
        if len(ws) <= 2 and ws[0] == "not" and self.steps and self.steps[-1].kind == "turn" and self.steps[-1].side != side:
            return  # "turn left at the lights, not right": the side just named, said again
        k = _skip_count(ws)
        signal = c.sig or (self.pending is not None and self.pending["signal"])
        self.steps.append(Step("straight", side, k, signal))
        self.last_skip, self.pending = self._skipped(side, signal, k), None
        # "don't take the first left, take the second" said without a comma
        sp = c.sides[0][0]
        pos = [i for i, w in enumerate(ws) if w in _TAKE_AFTER_SKIP and i > sp and not (i == sp + 1 and w == "turn")]
        if pos:
            m = _ordinal(ws[pos[0] :])
            skips = max(m - k - 1, 0) if m is not None and "next" not in ws[pos[0] :] else 0
            self.steps.append(Step("turn", side, skips, signal))
            self.last_skip = None

    def turn(self, c: "_Clause") -> None:
        """A turn: "take the third right", "left at the second light", "turn right after the lights"."""
        ws, side, n, pending = c.ws, c.sides[0][1], c.n, self.pending
        signal = c.sig or (pending is not None and pending["signal"] and not c.has_junc)
        if not c.place and c.refers_back and self.steps:
            signal = self.last_signal()
        if n is None and pending is not None and pending.get("n"):
            n = pending["n"]
        after = _after_place(ws)
        if after is not None:
            cut, a_sig, a_n = after
            self.steps.append(Step("straight", None, a_n, a_sig))
            signal = c.sig and not a_sig
            if n is not None and _ordinal(ws[:cut]) is None:
                n = None  # "turn right after the second set of lights": the ordinal counts the signals passed
        skips = (n or 1) - 1
        ls = self.last_skip
        # after passing junctions of the same kind (a named side, or none), ordinals count from the start
        if ls is not None and ls[0] in (side, None) \
                and ls[1] == signal and n is not None and "next" not in ws:
            skips = max(n - ls[2] - 1, 0)  # ordinals after a skip count from the start
        if len(c.sides) > 1 and n is None and all(w in SIDES or w in _LIST_FILLER for w in ws):
            self.steps += [Step("turn", s, 0, signal) for _, s in c.sides]  # "left right left"
        else:
            reps = _repeat_count(ws) if (n or 1) == 1 and after is None else 1
            if reps == 1 and pending is not None and (n or 1) == 1:
                reps = pending.get("reps", 1)
            self.steps += [Step("turn", side, skips, signal)] * reps
        self.last_skip, self.pending = None, None

    def sideless(self, c: "_Clause") -> None:
        """A clause that names no side: "and again", "take the next one" after a skip, "cross two
        junctions", "at the second junction, ...", "go straight"."""
        ws, n, place, sig = c.ws, c.n, c.place, c.sig
        if "again" in ws and self.steps and self.steps[-1].kind == "straight" and not place:
            prev = self.steps[-1]
            self.steps[-1] = Step("straight", prev.side, prev.skips + 1, prev.signal)  # "..., and again at the one after"
            return
        if "again" in ws and self.steps and self.steps[-1].kind == "turn" and n in (None, 1) \
                and not set(ws) & (STRAIGHT | SKIP | NEG):
            prev = self.steps[-1]  # "turn left at the lights, and again at the next lights": the turn once more
            self.steps.append(Step("turn", prev.side, 0, sig if place else prev.signal))
            self.last_skip, self.pending = None, None
            return
        if self.extends_skip(c) or self.turn_after_skip(c) or self.repeats_last_turn(ws):
            return
        if not place and self.steps and set(ws) & (STRAIGHT | SKIP) and set(ws) & {"next", "more"} \
                and any(w in COUNT for w in ws) and not set(ws) & NEG:
            # "go straight through the next two", "cross two more": junctions of the kind named just before
            k = _skip_count(ws)
            self.steps.append(Step("straight", None, k, self.last_signal()))
            self.last_skip, self.pending = self._skipped(None, self.last_signal(), k), None
            return
        if not place and ("not" in ws or "don't" in ws):
            return  # "..., not the first one" / "don't turn"
        if place and not _is_travel(ws):
            after = _after_place(ws)
            if after is not None and ws[after[0]] == "after" and not set(ws) & (STRAIGHT | MOTION | NEG):
                # "after the corner, take the next left": the place is passed first (convention 2, "after the lights")
                _, a_sig, a_n = after
                self.steps.append(Step("straight", None, a_n, a_sig))
                self.mentions = True
                self.last_skip, self.pending = None, None
            elif set(ws) & (STRAIGHT | SKIP | MOTION | NEG):
                ls = self.last_skip
                if (ls is not None and ls[1] == sig and n is not None and n == ls[2] + 1 and self.steps
                        and self.steps[-1].kind == "straight" and "next" not in ws):
                    # "straight at the first crossing, straight at the second crossing, ...": the count goes on
                    prev = self.steps[-1]
                    self.steps[-1] = Step("straight", prev.side, prev.skips + 1, prev.signal)
                    self.last_skip, self.pending, self.mentions = (ls[0], ls[1], ls[2] + 1), None, True
                    return
                k = _skip_count(ws)
                self.steps.append(Step("straight", None, k, sig))
                self.mentions = True
                self.last_skip, self.pending = self._skipped(None, sig, k), None
            else:  # "at the second junction, ..." / "when you get to the lights, ..." / "at the next two lights, ..."
                # (a pass just before stays on record: "at intersection 1: straight. at intersection 2: turn left")
                keep = self.last_skip if n is not None and n > 1 and "next" not in ws else None
                self.pending, self.last_skip = {"signal": sig, "n": n, "reps": _repeat_count(ws)}, keep
            return
        if place:  # travel: "drive to the second signal and ..."
            self.pending, self.last_skip = {"signal": sig, "n": n if n and n > 1 else None}, None
            return
        self.straight_on(ws)

    def extends_skip(self, c: "_Clause") -> bool:
        """"don't take the first left, and don't take the second either, take the third" / "don't turn right at the
        first set of lights, or the second, but at the third": a sideless skip of the next ordinal right after a
        skip extends it (what follows counts from the start, convention 3)."""
        ws, n, ls = c.ws, c.n, self.last_skip
        if ls is None or n is None or n != ls[2] + 1 or not self.steps or self.steps[-1].kind != "straight":
            return False
        negated = bool(set(ws) & {"not", "don't", "nor", "neither"})
        if not (negated or set(ws) <= _SKIP_LIST_WORDS | set(ORDINAL)) or set(ws) & (STRAIGHT | MOTION) - {"turn"}:
            return False
        prev = self.steps[-1]
        self.steps[-1] = Step("straight", prev.side, prev.skips + 1, prev.signal)
        self.last_skip = (ls[0], ls[1], ls[2] + 1)
        return True

    def repeats_last_turn(self, ws: list[str]) -> bool:
        """"..., two times" / ", twice": the previous turn is made again."""
        reps = _repeat_count(ws)
        if reps < 2 or not self.steps or self.steps[-1].kind != "turn" or \
                set(ws) - _REPEAT_WORDS - set(COUNT):
            return False
        self.steps += [self.steps[-1]] * (reps if "more" in ws else reps - 1)  # "do it two more times": two again
        return True

    def turn_after_skip(self, c: "_Clause") -> bool:
        """"... and take the next one" / "take the second" after a skip."""
        ws, n, ls = c.ws, c.n, self.last_skip
        refers_one = "one" in ws and not c.place
        bare_ordinal = n is not None and set(ws) <= _BARE_ORDINAL_WORDS | set(ORDINAL)  # "..., but at the third"
        if ls is None or ls[0] is None or "not" in ws or not (c.refers_back or refers_one or bare_ordinal
                                                              or (n is not None and not c.place)):
            return False
        side, s_sig, k = ls
        side = side or next((s.side for s in reversed(self.steps) if s.kind == "turn"), None)
        if side is None:
            return False
        skips = 0 if ("next" in ws or n is None) else max(n - k - 1, 0)
        self.steps.append(Step("turn", side, skips, s_sig or c.sig))
        self.last_skip, self.pending = None, None
        return True

    def straight_on(self, ws: list[str]) -> None:
        if self.pending is not None and set(ws) & MOTION and not _is_travel(ws) and not set(ws) & {"for", "a"}:
            self.steps.append(Step("straight", None, 1, self.pending["signal"]))  # "at the lights, keep going"
            self.last_skip, self.pending = self._skipped(None, self.pending["signal"], 1), None
        elif "straight" in ws and not _is_travel(ws) and not set(ws) & {"for", "meters", "a"}:
            if self.pending is not None:
                self.steps.append(Step("straight", None, 1, self.pending["signal"]))
                self.last_skip, self.pending = self._skipped(None, self.pending["signal"], 1), None
            else:
                self.bare_straight = True

    def result(self) -> ParseResult:
        steps = self.steps
        if not steps and self.bare_straight:
            steps = [Step("straight", None, 1, False)]  # convention 5: the whole instruction is "go straight"
        toks = steps_to_tokens(steps) if steps else ()
        return ParseResult(toks, steps, self.mentions or bool(toks))


#: words a list of sides may hold besides them ("left right left", "it's like left left right left")
_LIST_FILLER = frozenset({"a", "turn", "take", "go", "then", "it's", "like", "just", "so", "um", "uh", "ok", "okay"})
#: a clause of only these is a discourse word between directions ("..., next so, pass one signal")
_DISCOURSE = frozenset({"next", "so", "now", "ok", "okay", "um", "uh", "erm", "hmm", "then", "well", "yeah", "alright"})
#: the words of a piece that names only an ordinal ("but at the third", "then the fourth one")
_BARE_ORDINAL_WORDS = frozenset({"but", "at", "the", "one", "and", "then", "instead", "rather", "lights", "set", "of", "signal"})
#: a verbless piece that lists the next junction skipped ("..., or the second, but ...")
_SKIP_LIST_WORDS = frozenset({"or", "nor", "the", "one", "either", "neither", "and", "set", "of", "lights", "light",
                              "junction", "ones"})
_REPEAT_WORDS = {"twice", "times", "in", "a", "row", "please", "over", "again", "that's", "it", "do", "more", "that"}
_TAKE_AFTER_SKIP = {"take", "turn", "pick", "grab", "make", "but", "get", "do", "hang", "veer", "swing", "bear", "steer"}


class _Clause:
    """The facts about one clause that the parse rules look at."""

    def __init__(self, ws: list[str], sides: list[tuple[int, str]]):
        self.ws, self.sides = ws, sides
        self.has_junc = not JUNCTION.isdisjoint(ws)
        self.sig = not SIGNAL.isdisjoint(ws)
        self.place = self.has_junc or self.sig
        self.neg_pos = min([i for i, w in enumerate(ws) if w in NEG or (w in SKIP and _skips_something(ws, i))]
                           or [len(ws)])
        self.n = _ordinal(ws)
        self.bare_ordinal = self.n is not None and any(
            w in ORDINAL and (i + 1 == len(ws) or ws[i + 1] in ("one", ",")) for i, w in enumerate(ws))
        # "at the next one", "at the second": the place is the kind of junction named just before
        self.refers_back = "at" in ws and ("one" in ws or ws[-1:] == ["next"] or self.bare_ordinal) and not self.place


def parse_words(words: list[str]) -> ParseResult:
    p = _Parser()
    for ws in _clauses(_prepare(words)):
        p.clause(ws)
    return p.result()


def parse(text: str) -> ParseResult:
    """Parse one instruction; ``tokens`` is empty when no behaviour was found."""
    return parse_words(corrections(question_tags(split_words(text))))
