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

from kitti_lang.language.corpus import lexicon_words
from kitti_lang.language.text import COMMON_WORDS, COUNT_WORDS, ORDINAL_WORDS, SpellFixer, split_words
from kitti_lang.language.tokens import Step, steps_to_tokens

ORDINAL = {w: i + 1 for i, w in enumerate(ORDINAL_WORDS)} | {"next": 1}
COUNT = {w: i + 1 for i, w in enumerate(COUNT_WORDS)} | {"couple": 2, "twice": 2}
SIDES = {"left": "L", "right": "R", "lefts": "L", "rights": "R"}
JUNCTION = {"junction", "junctions", "intersection", "intersections", "crossroad", "crossroads", "crossing",
            "crossings", "corner", "corners", "crossstreet", "crossstreets", "fourway", "fourways", "roundabout"}
SIGNAL = {"light", "lights", "signal", "signals", "stoplight", "stoplights", "signalized"}
SKIP = {"skip", "ignore", "pass", "miss", "avoid", "leave", "past", "bypass"}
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
               "without", "don't", "available", "opportunity", "chance", "hand", "junction", "intersection"})
_FIXER = SpellFixer({w: 100 for w in _LEXICON}, known=COMMON_WORDS | lexicon_words())
_MERGE = {("four", "way"): "fourway", ("cross", "street"): "crossstreet", ("cross", "streets"): "crossstreets",
          ("stop", "light"): "stoplight", ("stop", "lights"): "stoplights", ("four", "ways"): "fourways"}
_DEST_START = {"destination", "see", "find"}


@dataclass
class ParseResult:
    tokens: tuple[str, ...]
    steps: list[Step] = field(default_factory=list)
    #: True when some clause named a behaviour word (a side, straight, a skip) even if nothing was decoded
    mentions_behaviour: bool = False


def _prepare(words: list[str]) -> list[str]:
    """Typo repair, compound nouns, and leading discourse words ("right, so", "ok")."""
    fixed = []
    for w in words:
        f = _FIXER.fix(w)
        fixed.append(f if f is not None else w)
    out: list[str] = []
    i = 0
    while i < len(fixed):
        pair = tuple(fixed[i : i + 2])
        if pair in _MERGE:
            out.append(_MERGE[pair])
            i += 2
            continue
        out.append(fixed[i])
        i += 1
    if out[:3] == ["right", ",", "so"] or out[:2] == ["right", "so"]:
        out = out[2:] if out[1] == "so" else out[3:]
    return out


def _side_at(words: list[str], i: int) -> str | None:
    """The side named by words[i], or None when it is not a direction ("right away", "we left")."""
    w = words[i]
    if w not in SIDES:
        return None
    prev = words[i - 1] if i > 0 else ""
    nxt = words[i + 1] if i + 1 < len(words) else ""
    if w.startswith("left") and prev in _PRONOUN and (
            prev not in ("you", "u") or nxt not in ("at", "onto", "into", "on", "", ",", ".", "then", "and")):
        return None
    if w.startswith("left") and nxt in ("over", "behind", "early"):
        return None
    if w == "right":
        if prev in ("the", "is", "this", "that") and nxt in ("car", "way", "place", "direction", "answer", "address"):
            return None
        if prev in ("all", "that's", "you're", "exactly"):
            return None
        if nxt in ADVERB_AFTER_RIGHT and (prev in SIDES or prev not in TURN_VERBS | {"a", "the", "to", "your"} | set(ORDINAL)):
            return None
    return SIDES[w]


def _clauses(words: list[str]) -> list[list[str]]:
    out: list[list[str]] = []
    cur: list[str] = []
    i = 0
    while i < len(words):
        w = words[i]
        nxt = words[i + 1] if i + 1 < len(words) else ""
        cut, skip, keep = False, 1, False
        if w in (",", ".", ";", "!", "?", ":", "&", "and", "then", "afterwards", "finally", "lastly", "later"):
            cut = True
        elif w == "followed":
            cut, skip = True, 2 if nxt == "by" else 1
        elif w == "but":
            cut, keep = True, True
        elif w in ("after", "post") and nxt in ("that", "which", "this"):
            cut, skip = True, 2
        elif w in ("turn", "take", "veer", "steer", "head", "pick", "make", "hang", "grab", "go") and cur and \
                set(cur) & (NEG | SKIP) and (set(cur) & (JUNCTION | SIGNAL | set(SIDES))) and \
                cur[-1] not in set(SIDES) | NEG | {"to", "you", "the", "a"}:
            cut, keep = True, True  # "don't turn at the first lights turn right at the second one"
        elif w == "next" and (nxt == "," or nxt in TURN_VERBS or nxt in ("drive", "keep", "continue")) and \
                (not cur or cur[-1] not in ("the", "at", "a", "your")):
            cut = True
        elif w == "once" and nxt in ("that's", "you've", "done"):
            cut = True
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
            if w == "next" and i > 0 and ws[i - 1] == "the" and i >= 2 and ws[i - 2] == "after":
                v = 2  # "the left after the next one"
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


def _after_place(ws: list[str]) -> tuple[bool, bool, int] | None:
    """'after the (Nth) lights / junction' in a turn clause: (present, signal, count)."""
    for i, w in enumerate(ws):
        if w in ("after", "past") and i + 1 < len(ws):
            rest = ws[i + 1 : i + 6]
            if "one" in rest:
                return None
            if any(x in SIGNAL for x in rest):
                n = _ordinal(rest) or 1
                return True, True, n
            if any(x in JUNCTION for x in rest):
                n = _ordinal(rest) or 1
                return True, False, n
    return None


def _is_travel(ws: list[str]) -> bool:
    """'drive until the junction', 'keep going till the lights', 'go to the end of the road' (not 'when you
    reach the junction', which names where the next decision is made)."""
    for i, w in enumerate(ws):
        if w in ("until", "till", "towards", "toward", "end", "ends"):
            return True
        if w in ("to", "up") and i > 0 and ws[i - 1] in ("head", "drive", "go", "continue", "proceed", "up", "get",
                                                          "come", "driving", "going", "road", "way"):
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
    if "destination" in ws or ws[:2] in (["you'll", "see"], ["you'll", "find"], ["it's", "on"], ["it's", "the"]):
        return True
    if (ws[0] in ("park", "stop", "pull") or ws[:2] == ["and", "park"]) and not set(ws) & {"take", "turn"}:
        return True
    if set(ws) & FILLER and not set(ws) & {"take", "turn", "first", "second", "third", "junction", "intersection"}:
        return True
    # "... on the right" with no verb of turning, skipping or counting
    if sides and "on" in ws and not set(ws) & (TURN_VERBS | SKIP | STRAIGHT | set(COUNT) | {"turns", "turn"}) \
            and _ordinal(ws) is None:
        return True
    return False


def _skip_count(ws: list[str]) -> int:
    for w in ws:
        if w in COUNT and COUNT[w] > 1:
            return COUNT[w]
    return 1


def parse_words(words: list[str]) -> ParseResult:
    words = _prepare(words)
    steps: list[Step] = []
    mentions = False
    bare_straight = False
    pending: dict | None = None  # place named by a travel/"at the ..." clause, for the next decision
    last_skip: tuple[str | None, bool, int] | None = None  # (side, signal, count) of the previous skip

    def last_signal() -> bool:
        return steps[-1].signal if steps else False

    for ws in _clauses(words):
        sides = [(i, s) for i in range(len(ws)) if (s := _side_at(ws, i)) is not None]
        if ws in (["next"], ["first"], ["now"], ["ok"]) or _is_filler(ws, sides):
            continue
        if "straight" in ws or sides or set(ws) & SKIP:
            mentions = True
        has_junc = any(w in JUNCTION for w in ws)
        sig = any(w in SIGNAL for w in ws)
        place = has_junc or sig
        neg_pos = min([i for i, w in enumerate(ws) if w in NEG or (w in SKIP and _skips_something(ws, i))] or [len(ws)])
        n = _ordinal(ws)
        bare_ordinal = n is not None and any(
            w in ORDINAL and (i + 1 == len(ws) or ws[i + 1] in ("one", ",")) for i, w in enumerate(ws))
        # "at the next one", "at the second": the place is the kind of junction named just before
        refers_back = "at" in ws and ("one" in ws or ws[-1:] == ["next"] or bare_ordinal) and not place

        if sides and neg_pos < sides[0][0]:
            # a skip: "ignore the first two lefts", "don't turn left at the lights", "not right"
            side = sides[0][1]
            if len(ws) <= 3 and ws[0] == "not" and steps and steps[-1].kind == "straight":
                prev = steps[-1]
                steps[-1] = Step("straight", side, prev.skips, prev.signal)  # "go straight at the light, not right"
                continue
            k = _skip_count(ws)
            signal = sig or (pending is not None and pending["signal"])
            steps.append(Step("straight", side, k, signal))
            last_skip, pending = (side, signal, k), None
            # "don't take the first left, take the second" said without a comma
            sp = sides[0][0]
            pos = [i for i, w in enumerate(ws) if w in ("take", "turn", "pick", "grab", "make", "but", "get", "do")
                   and i > sp and not (i == sp + 1 and w == "turn")]
            if pos:
                m = _ordinal(ws[pos[0] :])
                skips = max(m - k - 1, 0) if m is not None and "next" not in ws[pos[0] :] else 0
                steps.append(Step("turn", side, skips, signal))
                last_skip = None
            continue

        if sides:
            # a turn: "take the third right", "left at the second light", "turn right after the lights"
            side = sides[0][1]
            signal = sig or (pending is not None and pending["signal"] and not has_junc)
            if not place and refers_back and steps:
                signal = last_signal()
            if n is None and pending is not None and pending.get("n"):
                n = pending["n"]
            after = _after_place(ws)
            if after is not None:
                _, a_sig, a_n = after
                steps.append(Step("straight", None, a_n, a_sig))
                signal = sig and not a_sig
            skips = (n or 1) - 1
            if last_skip is not None and last_skip[0] in (side, None if bare_ordinal else side) \
                    and last_skip[1] == signal and n is not None and "next" not in ws:
                skips = max(n - last_skip[2] - 1, 0)  # ordinals after a skip count from the start
            if len(sides) > 1 and n is None and all(w in SIDES or w in ("a", "turn", "take", "go", "then") for w in ws):
                steps += [Step("turn", s, 0, signal) for _, s in sides]  # "left right left"
            else:
                steps.append(Step("turn", side, skips, signal))
            last_skip, pending = None, None
            continue

        # no side named
        if "again" in ws and steps and steps[-1].kind == "straight" and not place:
            prev = steps[-1]
            steps[-1] = Step("straight", prev.side, prev.skips + 1, prev.signal)  # "..., and again at the one after"
            continue
        refers_one = "one" in ws and not place
        if last_skip is not None and last_skip[0] is not None and (refers_back or refers_one or (n is not None and not place)) \
                and "not" not in ws:
            # "... and take the next one" / "take the second" after a skip
            side, s_sig, k = last_skip
            side = side or next((s.side for s in reversed(steps) if s.kind == "turn"), None)
            if side is not None:
                skips = 0 if ("next" in ws or n is None) else max(n - k - 1, 0)
                steps.append(Step("turn", side, skips, s_sig or sig))
                last_skip, pending = None, None
                continue
        if not place and ("not" in ws or "don't" in ws):
            continue  # "..., not the first one" / "don't turn"
        if place and not _is_travel(ws):
            moving = set(ws) & (STRAIGHT | SKIP | MOTION | NEG) or "without" in ws
            if moving:
                k = _skip_count(ws)
                steps.append(Step("straight", None, k, sig))
                mentions = True
                last_skip, pending = (None, sig, k), None
            else:  # "at the second junction, ..." / "when you get to the lights, ..."
                pending, last_skip = {"signal": sig, "n": n}, None
            continue
        if place:  # travel: "drive to the second signal and ..."
            pending, last_skip = {"signal": sig, "n": n if n and n > 1 else None}, None
            continue
        if pending is not None and not sides and set(ws) & MOTION and not _is_travel(ws) and not set(ws) & {"for", "a"}:
            steps.append(Step("straight", None, 1, pending["signal"]))  # "at the lights, keep going"
            pending = None
            continue
        if "straight" in ws and not _is_travel(ws) and not set(ws) & {"for", "meters", "a"}:
            if pending is not None:
                steps.append(Step("straight", None, 1, pending["signal"]))
                pending = None
            else:
                bare_straight = True
    if not steps and bare_straight:
        steps = [Step("straight", None, 1, False)]  # convention 5: the whole instruction is "go straight"
    toks = steps_to_tokens(steps) if steps else ()
    return ParseResult(toks, steps, mentions or bool(toks))


def parse(text: str) -> ParseResult:
    """Parse one instruction; ``tokens`` is empty when no behaviour was found."""
    return parse_words(split_words(text))
