"""Cut a normalised instruction into clauses that can be encoded one by one.

A long instruction is a sequence of short directions joined by sequencing words ("then", "and then",
"after that", "followed by", commas, full stops, ...). The NLE encodes each of these clauses on its own
and concatenates the tokens: the model then never has to count through a 15-decision plan, and a
phrasing it has not seen as a whole is often a sequence of clauses it has seen.

The instruction is first cut at every sequencing mark (punctuation, "then", "and", "followed by",
"after that", "afterwards", "finally", "lastly", "from there", "post that"); the pieces are then joined
again wherever reading them apart could change the meaning under the conventions of
:mod:`kitti_lang.language.tokens`:

* a piece that is an arrival or goal ("it's the building on the left", "park on the left") or a bare
  travel phrase ("carry on straight", "keep following the road") names no decision (conventions 5, 6)
  and is left out, unless it is all there is; an arrival inside a piece ends that piece;
* a piece that names no side ("left", "right", "lefts", "rights") is joined to the piece after it:
  a travel phrase ("drive up to the lights, then turn left"), "at the second set of lights, turn
  right", a straight-through whose side convention 4 takes from what follows ("cross the junction,
  then turn right"); the last piece of an instruction, if it names no side, is joined to the one before,
  unless it goes straight through junctions (it takes the side of the one before, convention 4);
* a piece that refers back is joined to the one before it: one that names no side and is a bare count
  ("twice", not "cross three junctions") or very short ("and again"), a trailing correction ("not the
  first two"), one with "the next one" / "set" / "again" / "another" / "it", one with an ordinal after
  a pass or skip that is elliptical or about the same side (counted from the start, convention 3:
  "skip the first left, then take the third left", "go through the first junction and turn left at
  the second"), and a list of passed turns ("go past the first left and the second left").

The split works on the word list of :func:`kitti_lang.language.text.normalise` (lower case,
punctuation as words, numerals canonicalised) and never changes a word; the sequencing words at a cut
are dropped. An instruction without a cut is one clause, encoded as before.

:func:`decode_clauses` reads the clauses with the model and puts the tokens together (repetitions,
a turn named by its ordinal alone read as "take the ..." (:func:`with_verb`), bare sides, two repairs,
convention 4 across clauses; see there); the encoder reads clauses about traffic signals also as
clauses about plain junctions (:func:`signals_as_junctions`). Every rule here is about sequencing words,
sides, counts and ordinals, none about a template of the corpus generator; the rules were chosen on
the validation splits only (``kitti-lang nle-eval``: ``val``, ``val_long_plans``).
"""

from __future__ import annotations

from kitti_lang.language.text import COUNT_WORDS, DISCOURSE_AFTER_RIGHT, ORDINAL_WORDS, PLACE_WORDS, its_direction
from kitti_lang.language.tokens import DEFAULT_STRAIGHT_SIDE

#: words that end a clause where they stand (dropped at a cut)
_CUT_MARKS = frozenset({".", ";", "!", "?", ":", ","})
#: sequencing words (single or pairs) that start a new clause (dropped at a cut)
_CUT_WORDS = frozenset({"then", "and", "afterwards", "afterward", "subsequently", "finally", "lastly", "later"})
_CUT_PAIRS = frozenset({("followed", "by"), ("after", "that"), ("after", "this"), ("after", "which"),
                        ("post", "that"), ("from", "there"), ("from", "here")})
#: sequencing phrases and discourse fillers at the start of a clause ("once that's done, ...", "um, ...",
#: "now ..."): not cut at (the join rules below see them as part of the clause), but left out of what
#: the model reads (:func:`clause_spans` trims them)
_LEAD_PHRASES: tuple[tuple[str, ...], ...] = tuple(sorted({
    (a, b, *rest) for a in ("once", "when", "after") for b, *rest in (
        ("that's", "done"), ("that", "is", "done"), ("you've", "done", "that"), ("you", "have", "done", "that"),
        ("done",))} | {(w,) for w in ("um", "uh", "erm", "hmm", "basically", "yeah", "okay", "ok", "so", "well", "now",
                                      "next", "and", "then", ",")} | {("you", "know"), ("i", "mean")},
    key=len, reverse=True))
#: _LEAD_PHRASES by first word, in the same order (longest first)
_LEAD_BY_FIRST: dict[str, list[tuple[str, ...]]] = {}
for _ph in _LEAD_PHRASES:
    _LEAD_BY_FIRST.setdefault(_ph[0], []).append(_ph)
_TRAIL_WORDS = frozenset({",", "and", "then", "um", "uh", "erm", "hmm", "so", "yeah", "okay", "ok", "well"})
#: "now" / "next" directly before one of these verbs starts a new direction ("now take the left", "go left
#: next take the second right"); elsewhere they are part of a phrase ("right now", "the next left")
_DIRECTION_VERBS = frozenset({"take", "turn", "go", "make", "hang", "get", "grab", "bear", "veer", "head", "swing",
                              "steer", "pick", "do", "drive", "keep", "continue", "pass", "skip", "ignore", "cross",
                              "carry", "proceed", "stay", "follow"})
_DETERMINERS = frozenset({"the", "a", "an", "your", "this", "that", "my", "our"})
_SIDE_WORDS = frozenset({"left", "right", "lefts", "rights"})
#: after "right" these make it an adverb ("right away"), not a side
_NOT_SIDE_AFTER_RIGHT = frozenset({"away", "now", "after", "before", "there", "here", "behind", "ahead", "back"})
_ORDINAL_COUNTS = frozenset(ORDINAL_WORDS[1:])
_ORDINALS = _ORDINAL_COUNTS | {"number", "last"}
_COUNTS = frozenset(COUNT_WORDS[1:]) | {"couple", "twice", "times"}
_PASSING = frozenset({"skip", "ignore", "pass", "past", "miss", "avoid", "leave", "don't", "not", "through",
                      "straight", "cross", "without", "by"})
_BACK_REFERENCE = frozenset({"ones", "set", "sets", "it", "there", "again", "same", "another", "more"})
#: "one" stands for a noun named before after these ("the next one", "the second one"), else it is a count
_ONE_AFTER = frozenset({"the", "next", "that", "this", "same", "last"}) | frozenset(ORDINAL_WORDS)
_LIST_START = frozenset({"the", "a"}) | frozenset(ORDINAL_WORDS)
_NOUNS = _SIDE_WORDS | frozenset({"junction", "signal", "turn", "turning", "road", "street", "exit", "opening", "way",
                                  "lane", "side", "hand", "available", "opportunity", "chance"})


def names_side(words: list[str]) -> bool:
    """Whether a clause names a side as a direction (not "right away", "right now")."""
    for i, w in enumerate(words):
        if w in _SIDE_WORDS:
            nxt = words[i + 1] if i + 1 < len(words) else ""
            prev = words[i - 1] if i else ""
            if w == "right" and nxt in _NOT_SIDE_AFTER_RIGHT and prev not in ("a", "the", "your", "to", "first", "next"):
                continue
            if nxt in ("?", "lane", "lanes") or w == "right" and prev in ("that's", "you're", "all"):
                continue  # "the second left, right?", "the left lane", "that's right"
            return True
    return False


def _pieces(words: list[str]) -> list[tuple[int, int, int]]:
    """Cut at every sequencing mark -> (start, end, mark_start) spans: ``words[start:end]`` is the piece,
    ``words[mark_start:start]`` the marks before it (empty for the first piece)."""
    out: list[tuple[int, int, int]] = []
    i, n, start, mark = 0, len(words), 0, 0
    while i < n:
        k = _cut_length(words, i) if words[i] in _CUT_START else 0
        if k:
            if i > start:
                out.append((start, i, mark))
                mark = i
            i += k
            start = i
            continue
        i += 1
    if n > start:
        out.append((start, n, mark))
    return out


#: the words a cut can start with (:func:`_cut_length` is 0 at any other word)
_CUT_START = _CUT_MARKS | _CUT_WORDS | {a for a, _ in _CUT_PAIRS} | {"now", "next"}


def _cut_length(words: list[str], i: int) -> int:
    """How many words from ``i`` on are sequencing words of a cut (0: none)."""
    w, n = words[i], len(words)
    if i + 1 < n and (w, words[i + 1]) in _CUT_PAIRS:
        return 2
    if w in _CUT_MARKS or w in _CUT_WORDS:
        return 1
    if w in ("now", "next") and i and i + 1 < n and words[i + 1] in _DIRECTION_VERBS \
            and words[i - 1] not in _DETERMINERS:  # not "the next turn"
        return 1
    return 0


def _lead_length(words: list[str], s: int, e: int) -> int:
    """How many words at the start of ``words[s:e]`` are sequencing phrases or fillers (always leaving
    one word)."""
    k = s
    while k < e - 1:
        ph = next((ph for ph in _LEAD_BY_FIRST.get(words[k], ())
                   if tuple(words[k : k + len(ph)]) == ph and k + len(ph) < e), None)
        if ph is None:
            break
        k += len(ph)
    return k - s


def _elliptical_ordinal(piece: list[str]) -> bool:
    """An ordinal ("second", "number three") with no noun after it: "turn left at the second", "the third one"."""
    for i, w in enumerate(piece):
        if (w in _ORDINAL_COUNTS or w == "next" and i) and not set(piece[i + 1 : i + 4]) & _NOUNS:
            return True
    return False


def _last_side(words: list[str]) -> str | None:
    return next((w.rstrip("s") for w in reversed(words) if w in _SIDE_WORDS), None)


_STRAIGHT_WORDS = frozenset({"through", "past", "cross", "straight", "pass", "skip", "ignore", "miss", "don't",
                             "without", "avoid", "leave", "forward"})
_PLACE_NOUNS = frozenset({"junction", "signal"})
_TRAVEL_WORDS = frozenset({"until", "till", "to", "reach", "get", "see", "end", "for", "hit", "and"})


def straight_only(piece: list[str]) -> bool:
    """A piece that goes straight through junctions without naming a side ("cross two junctions",
    "go through the lights", "pass three signals without turning"): its side is the nearest side named
    after it (convention 4), which :func:`decode_clauses` gives it from the neighbouring clauses."""
    ws = set(piece)
    return (not names_side(piece) and bool(ws & _STRAIGHT_WORDS) and bool(ws & _PLACE_NOUNS)
            and not ws & _TRAVEL_WORDS and not _elliptical_ordinal(piece) and not _back_words(piece))


def _back_words(piece: list[str]) -> set[str]:
    """The words of ``piece`` that refer back (:data:`_BACK_REFERENCE`); "more" only without a place noun after it
    ("cross two more", not "cross one more junction", which says what it passes)."""
    ws = set(piece) & _BACK_REFERENCE
    if "more" in ws and set(piece[piece.index("more") + 1 :]) & _PLACE_NOUNS:
        ws.discard("more")
    return ws


def _refers_back(piece: list[str], before: list[str]) -> bool:
    """Whether ``piece`` needs the clause ``before`` to be understood (see the module docstring)."""
    if _back_words(piece):
        return True
    if _correction(piece):
        return True  # "take the third right, not the first two": adds nothing to the clause before (convention 3)
    if any(w == "one" and i and piece[i - 1] in _ONE_AFTER for i, w in enumerate(piece)):
        return True
    if not names_side(piece) and set(piece) & _COUNTS and len(piece) <= 3 and not set(piece) & _PLACE_NOUNS:
        return True  # "twice", "three times" (not "cross three junctions")
    if set(piece) & _ORDINALS and set(before) & _PASSING and (
            _elliptical_ordinal(piece) or _last_side(piece) == _last_side(before)):
        return True  # counted from the start (convention 3): "skip the first left, then take the third left"
    if piece[0] in _LIST_START and not set(piece) & {"take", "turn", "go", "make", "hang", "at"}:
        # "... the first left and the second left": a list, unless it is a whole direction
        return bool(set(before) & _PASSING)
    return False


#: how an arrival or a goal begins ("it's the building on the left", "our destination is on the right", "park on
#: the left"): a piece that begins so is not a direction, and the side in it is not a turn (convention 6)
_ARRIVAL_STARTS: tuple[tuple[str, ...], ...] = (
    ("it's",), ("it", "is"), ("it", "will"), ("it'll",), ("the", "destination"), ("your", "destination"),
    ("our", "destination"), ("my", "destination"), ("the", "place"), ("the", "building"), ("you'll", "see"),
    ("you'll", "find"), ("you", "will", "see"), ("you", "will", "find"), ("you", "can", "see"), ("park",),
    ("pull", "over"), ("pull", "in"), ("stop", "on"), ("stop", "at", "the", "building"), ("stop", "there"), ("stop", "by"),
    ("stop", "outside"), ("stop", "near"), ("stop", "next"), ("stop", "in", "front"), ("drop", "me"), ("let", "me", "out"),
    ("and", "park"), ("you're", "there"),
    ("you", "are", "there"), ("you", "have", "arrived"), ("you've", "arrived"), ("that's", "it"),
    ("we're", "the"), ("we", "are", "the"), ("i'm", "the"), ("i", "am", "the"))  # "we're the third house on the right"


_ARRIVAL_BY_FIRST: dict[str, tuple[tuple[str, ...], ...]] = {
    w: tuple(a for a in _ARRIVAL_STARTS if a[0] == w) for w in {a[0] for a in _ARRIVAL_STARTS}}


_OWNER_WORDS = frozenset({"the", "my", "our", "your", "her", "his", "their"})
#: the goals of a piece "the <goal> is / will be ..." (an arrival; not "the trick is to miss the first right")
_GOALS = frozenset({"hotel", "house", "home", "venue", "shop", "store", "office", "building", "entrance", "door", "drive",
                    "driveway", "school", "station", "restaurant", "pub", "church", "flat", "apartment", "hospital",
                    "garage", "hall", "cafe", "bar", "gym", "library", "museum", "bank", "clinic", "surgery", "unit",
                    "warehouse", "depot", "farm", "cottage", "gate", "address", "party"})


#: what makes a piece that ends "on the right" a direction, not where the goal is ("take the first on the right")
_NOT_A_GOAL_PIECE = frozenset({"take", "turn", "make", "go", "head", "hang", "bear", "veer", "steer", "swing", "get",
                               "grab", "pull", "next", "first", "second", "third", "fourth", "fifth", "one", "junction",
                               "signal", "road", "street", "turning", "exit", "side", "skip", "miss", "ignore", "pass",
                               "don't", "not", "then", "after", "again", "<unk>", "turns", "turnings", "lefts",
                               "rights", "past", "through", "cross", "straight", "without", *COUNT_WORDS}) | PLACE_WORDS


def arrival(piece: list[str]) -> bool:
    """Whether a piece (words between two cuts) is an arrival or goal phrase (:data:`_ARRIVAL_STARTS`), not a
    turn named after "it's" ("it's the second right", :func:`~kitti_lang.language.text.its_direction`), nor
    the place ahead that "you'll see some lights" names; a bare location ("on the left", "on your right") is
    one too."""
    if len(piece) <= 3 and piece[:1] == ["on"] and piece[-1] in ("left", "right"):
        return True
    if (len(piece) >= 3 and piece[-1] in ("left", "right") and (piece[-2] == "on" or piece[-3:-1] in (["on", "the"],
                                                                                            ["on", "your"]))
            and not set(piece) & (_NOT_A_GOAL_PIECE | _MOTION | _PASSING)):
        return True  # "drop is on left", "care home on right": where the goal is (no verb, place or ordinal)
    if piece[:3] == ["stop", "at", "the"] and set(piece[3:6]) & _GOALS:
        return True  # "stop at the second house on the left"
    if len(piece) >= 4 and piece[0] in _OWNER_WORDS and piece[1] in _GOALS and piece[2] in ("is", "will", "'s", "'ll"):
        return True  # "the hotel will be the second building on the right", "my house is the one on the left"
    if piece[:2] == ["you'll", "see"] and set(piece[2:5]) & (_PLACE_NOUNS | {"lights"}) and not names_side(piece):
        return False
    return (bool(piece) and any(tuple(piece[: len(a)]) == a for a in _ARRIVAL_BY_FIRST.get(piece[0], ()))
            and not its_direction(piece))


#: arrival starts that end the direction before them within a piece ("second right turn the destination will be on
#: your right", "carry on straight park on the left")
_ARRIVAL_WITHIN: tuple[tuple[str, ...], ...] = (
    ("the", "destination"), ("your", "destination"), ("our", "destination"), ("the", "place", "is"), ("it's", "the"),
    ("it's", "on"), ("you'll", "see", "it"), ("you'll", "find", "it"), ("you", "will", "find", "it"), ("park", "on"),
    ("we're", "the"), ("we", "are", "the"))


_ARRIVAL_WITHIN_FIRST = frozenset(a[0] for a in _ARRIVAL_WITHIN)


def _arrival_cut(words: list[str], s: int, e: int) -> int:
    """The end of piece ``words[s:e]`` before an arrival phrase inside it (:data:`_ARRIVAL_WITHIN`), else ``e``."""
    for j in range(s + 1, e):
        if words[j] in _ARRIVAL_WITHIN_FIRST and any(tuple(words[j : j + len(a)]) == a for a in _ARRIVAL_WITHIN) \
                and not its_direction(words[j:e]):
            return j
    return e


_MOTION = frozenset({"go", "keep", "continue", "carry", "drive", "driving", "going", "proceed", "stay", "move", "moving",
                     "head", "follow"})
_NOT_TRAVEL = (PLACE_WORDS | _ORDINALS | _COUNTS | _BACK_REFERENCE | _SIDE_WORDS | _PASSING - {"straight", "past", "by"}
               | {"first", "next", "one", "turn", "take"})


def travel(piece: list[str]) -> bool:
    """A travel phrase: motion with no junction, side, count or reference ("keep driving straight", "carry on
    straight", "go straight ahead for a bit", "follow the road", "carry on past the petrol station"), or a landmark
    passed ("past the pub", "by the pub"), which names no decision (conventions 5, 6)."""
    ws = set(piece)
    return bool(ws & _MOTION or piece[:1] in (["past"], ["by"])) and not ws & _NOT_TRAVEL


def _correction(piece: list[str]) -> bool:
    """A trailing correction that names no side: "not the first", "not the first two", "not the first one"."""
    return (len(piece) >= 3 and piece[0] == "not" and piece[1] == "the" and piece[2] in _ORDINAL_COUNTS | {"first"}
            and not names_side(piece))


def split_clauses(words: list[str]) -> list[list[str]]:
    """Normalised words of an instruction -> its clauses (non-empty word lists, in order); an
    instruction with no cut is one clause. Joined clauses keep the sequencing words between them;
    only the words at a cut are dropped."""
    return [words[s:e] for s, e in clause_spans(words)]


def clause_spans(words: list[str]) -> list[tuple[int, int]]:
    """The clauses of :func:`split_clauses` as (start, end) positions in ``words``; the words between
    two spans are the sequencing words of that cut."""
    lead = (2 if words[:2] == ["right", "so"] else 3 if words[:3] == ["right", ",", "so"]
            else 2 if words[:2] == ["right", ","] and len(words) > 2 and words[2] in DISCOURSE_AFTER_RIGHT else 0)
    if lead and len(words) > lead:  # "right, so head up the hill ...": a discourse word, not a side (as the rules read it)
        return [(s + lead, e + lead) for s, e in clause_spans(words[lead:])]
    pieces = _pieces(words)
    spans = [(s, _arrival_cut(words, s, e), m) for s, e, m in pieces]
    kept = [sp for sp in spans if not arrival(words[sp[0] : sp[1]]) and not travel(words[sp[0] : sp[1]])]
    if kept and len(kept) < len(spans):
        # an arrival or a travel phrase names no decision (conventions 5, 6), nor a side to go straight on
        spans = kept
        if len(spans) == 1:
            return [spans[0][:2]]
    if len(spans) <= 1:
        if not spans:  # no words, or only sequencing words
            return [(0, len(words))] if words else []
        return [(0, spans[0][1] if spans[0][1] < pieces[0][1] else len(words))]  # cut only before an arrival
    clauses: list[tuple[int, int]] = []  # (start, end) into words
    cs, ce = spans[0][0], spans[0][1]
    for s, e, _ in spans[1:]:
        cur, p = words[cs:ce], words[s:e]
        if names_side(cur) and not _refers_back(p, cur) and (names_side(p) or not _joins_back(p)):
            clauses.append((cs, ce))  # cut: a sideless p starts a clause that takes the next one's side
            cs, ce = s, e
        else:
            ce = e
    last = words[cs:ce]
    if clauses and not names_side(last) and not straight_only(last):
        # a sideless last clause belongs to the one before, unless it goes straight through junctions (its side
        # is the one before's, convention 4, which decode_clauses gives it)
        cs = clauses.pop()[0]
    clauses.append((cs, ce))
    # what the model reads of a clause starts after its sequencing phrases and fillers ("once that's done",
    # "um", "now"); the join rules above saw them
    out = []
    for s, e in clauses:
        s += _lead_length(words, s, e)
        s += its_direction(words[s:e]) if e - s > 2 else 0  # "it's the second right": the turn
        while e - s > 1 and words[e - 1] in _TRAIL_WORDS:  # "... and then, um": the cut words of a join
            e -= 1
        out.append((s, e))
    return out


def _joins_back(piece: list[str]) -> bool:
    """A sideless piece that completes the clause before it rather than the one after it: an
    arrival or filler phrase, or a bare count."""
    return len(piece) <= 2


#: "twice", "three times", "four times in a row": the whole decision is made that many times (convention 9)
_TIMES = {"twice": 2, "thrice": 3}
_TIMES_COUNT = {w: i + 1 for i, w in enumerate(COUNT_WORDS)}
_IN_A_ROW = (("in", "a", "row"), ("one", "after", "the", "other"), ("one", "after", "another"))


def repetition(words: list[str]) -> tuple[list[str], int]:
    """A clause that says its decision N times ("turn left twice", "left three times in a row", "take
    two lefts one after the other") -> (the clause saying it once, N); other clauses, and clauses
    that hold a sequencing word (joined ones, where the count may be about one part only) ->
    (words, 1)."""
    if any(w in _CUT_MARKS or w in _CUT_WORDS for w in words) or len(_pieces(words)) != 1:
        return words, 1
    for i, w in enumerate(words):
        n, k, repl = 0, 0, []
        if w in _TIMES:
            n, k = _TIMES[w], 1
        elif w in _TIMES_COUNT and i + 1 < len(words) and words[i + 1] == "times":
            n, k = _TIMES_COUNT[w], 2
        elif w in _TIMES_COUNT and i + 1 < len(words) and words[i + 1] in ("lefts", "rights") \
                and not set(words) & _STRAIGHT_WORDS:
            n, k, repl = _TIMES_COUNT[w], 2, ["a", words[i + 1][:-1]]  # "take two lefts" -> "take a left"
        if n >= 2 and (repl or names_side(words[:i])):
            rest = words[i + k :]
            for tail in _IN_A_ROW:
                if tuple(rest[: len(tail)]) == tail:
                    rest = rest[len(tail) :]
            return words[:i] + repl + rest, n
    return words, 1


def with_verb(words: list[str]) -> list[str]:
    """A clause that names a turn by its ordinal alone, with no verb before its side ("second right", "the first
    on the left", "third right at the lights", "second right turn") -> the same clause as a direction,
    "take the ..."; any other clause as it is. Such a clause is the commonest way to say a turn in a list
    of directions, and the corpus writes most of its turns with a verb."""
    rest = words[1:] if words[:1] == ["the"] else words
    if not rest or rest[0] not in ORDINAL_WORDS or not names_side(rest):
        return words
    side = next(i for i, w in enumerate(rest) if w in _SIDE_WORDS)
    if set(rest[:side]) & _DIRECTION_VERBS:  # a verb before the side: a direction already ("second junction turn left")
        return words
    return ["take", "the", *rest]


def _readings(words: list[str]):
    """-> the clause spans, each clause's (words without the repetition count, count) (:func:`repetition`),
    and what the model reads of each: those words, with a verb where the turn is named by an ordinal alone
    (:func:`with_verb`)."""
    spans = clause_spans(words) or [(0, len(words))]
    reps = [repetition(words[s:e]) for s, e in spans]
    return spans, reps, [with_verb(w) for w, _ in reps]


def clause_sources(words: list[str]) -> list[list[str]]:
    """What :func:`decode_clauses` reads first: each clause, without its repetition count, and with a verb
    when it names its turn by an ordinal alone (:func:`with_verb`)."""
    return _readings(words)[2]


_BARE_FILLER = frozenset({"you", "then", "and", "now", "immediately", "again", "go", "turn", "take", "a", "the",
                          "just", "so", "ok", "okay", "to", "hang", "make", "bear", "veer", "head", "steer"})


def _bare_side(words: list[str]) -> str | None:
    """"right", "then left", "you go right": one side word with nothing else that means something ->
    "L" / "R"; else None."""
    rest = [w for w in words if w not in _BARE_FILLER]
    if len(rest) == 1 and rest[0] in ("left", "right"):
        return "L" if rest[0] == "left" else "R"
    return None


#: a clause this short that names a side but comes out empty is a bare direction ("then right", "you right")
_BARE_SIDE_WORDS = 3


def decode_clauses(words: list[str], decode, first=None) -> tuple[list[tuple[str, ...]], float]:
    """Encode an instruction clause by clause: ``decode(list of word lists) -> [(tokens, probability)]``
    reads clauses (all at once, then one by one for the repairs); ``first``: its answer for
    :func:`clause_sources` when already computed (in a batch with other instructions). A clause that repeats its decision
    (:func:`repetition`) is read without the count and its tokens repeated. A bare direction after another
    clause ("..., then right") or a repeated one ("then right twice") that the model reads as nothing is the
    next turn to that side (repeated). Two repairs read a clause together with the one before it (or, for
    the first clause, after it), with the sequencing words between them, as the whole instruction would
    have been read:

    * a short clause that names a side but comes out empty (first, a bare "right" alone is as often an
      answer as a direction: "right, so take the second left");
    * a clause that comes out longer than an encoding may be (a run-away repetition).

    -> the tokens of each (possibly joined) clause, and the product of their probabilities."""
    from kitti_lang.language.tokens import MAX_ENCODING_LEN

    spans, reps, sources = _readings(words)
    outs = decode(sources) if first is None else first
    toks = [tuple(t) * n for (t, _), (_, n) in zip(outs, reps)]
    probs = [p for _, p in outs]
    for i, ((s, e), (src, n)) in enumerate(zip(spans, reps)):
        side = _bare_side(src)
        listed = i == 0 and len(reps) > 1 and reps[1][0] in (["left"], ["right"])  # "right, left, left, ..."
        if not toks[i] and side is not None and (n > 1 or i > 0 or listed):
            # "right twice": the next right, twice; "..., right, ...": a direction between directions (a bare side
            # first is as often an answer: "right, so take the second left")
            toks[i] = (side,) * n
    i = 0
    while i < len(spans):
        s, e = spans[i]
        bad = (not toks[i] and names_side(words[s:e]) and e - s <= _BARE_SIDE_WORDS) or len(toks[i]) > MAX_ENCODING_LEN
        if bad and len(spans) > 1:
            j = i - 1 if i > 0 else i + 1  # the neighbour it is read with
            a, b = min(i, j), max(i, j)
            joined = (spans[a][0], spans[b][1])
            (t, p), = decode([words[joined[0] : joined[1]]])
            spans[a : b + 1] = [joined]
            toks[a : b + 1] = [tuple(t)]
            probs[a : b + 1] = [p]
            i = a + 1
            continue
        i += 1
    toks = _resolve_straight_sides([words[s:e] for s, e in spans], toks)
    prob = 1.0
    for p in probs:
        prob *= p
    return toks, prob


#: a signal after one of these is passed before the decision ("turn left after the lights")
_PASSED_BEFORE = frozenset({"after", "past", "beyond"})
#: words that say how many decisions, or which one: without one, a clause is about one junction (the first or the
#: next one), and both readings agree on what the decision is
_HOW_MANY = frozenset(ORDINAL_WORDS[1:]) | frozenset(COUNT_WORDS[1:]) | {
    "twice", "thrice", "times", "couple", "number", "each", "every", "both", "row", "again", "another", "more", "last"}


def _junction_reading(words: list[str]) -> list[str] | None:
    """A clause whose only places are traffic signals, read with every signal as a plain junction
    (the canonical nouns of :func:`~kitti_lang.language.text.canonicalise`); None for any other clause,
    for one that passes a signal before its decision ("after", "past", "beyond" the signal), and for one
    with no word of how many or which (:data:`_HOW_MANY`), where both readings agree (a speed-up: the
    encodings of all 12,581 evaluated instructions are the same with and without it)."""
    if "signal" not in words or "junction" in words or not set(words) & _HOW_MANY:
        return None
    if any(w in _PASSED_BEFORE for w in words[: words.index("signal")]):
        return None  # "turn left after the lights": the turn is at the junction after the signal (TNL L)
    return ["junction" if w == "signal" else w for w in words]



def signals_as_junctions(decode):
    """``decode`` (word lists -> [(tokens, probability)]) with traffic signals read as a property of the
    junctions, not as a different kind of sentence.

    Conventions 1, 2, 3 and 9 of :mod:`kitti_lang.language.tokens` say the same thing of a junction and of
    a traffic signal; a signal only puts "T" before the tokens ("turn left at the third junction" =
    NL NL L, "... at the third set of lights" = TNL TNL TL; "turn right at the next two junctions" = R R,
    "... at the next two sets of lights" = TR TR). The model learns how to count from every phrasing
    of junctions, but only from those of signals that the corpus happens to pair with signals. So a
    clause whose only places are signals is read twice, side by side: as it is, which says whether
    every decision in it is at a signal (its tokens all start with "T"), and with its signals read as
    junctions, which says what the decisions are. When the first reading is all at signals and the
    second has none, the clause's tokens are the second reading's with "T" put before each; otherwise
    (a clause that passes a signal before a turn at a plain junction, "turn left after the lights" =
    TNL L) the first reading stands, and so it does for a clause that says it passes a signal first
    (:func:`_junction_reading`). Chosen on the validation splits (val 98.32 -> 98.36 %, val_long_plans
    92.40 -> 92.40 %; the passed-signal exception later, 96.50 -> 96.60 %)."""

    def dec(sources: list[list[str]]) -> list[tuple[tuple[str, ...], float]]:
        alt = [_junction_reading(s) for s in sources]
        outs = decode(list(sources) + [a for a in alt if a is not None])
        more = iter(outs[len(sources) :])
        res = []
        for (toks, p), a in zip(outs[: len(sources)], alt):
            if a is None:
                res.append((tuple(toks), p))
                continue
            toks_j, p_j = next(more)
            if toks and toks_j and all(t.startswith("T") for t in toks) and not any(t.startswith("T") for t in toks_j):
                res.append((tuple("T" + t for t in toks_j), p_j))
            else:
                res.append((tuple(toks), p))
        return res

    return dec


def _resolve_straight_sides(clauses: list[list[str]], toks: list[tuple[str, ...]]) -> list[tuple[str, ...]]:
    """Convention 4 across clauses: a straight-only clause (:func:`straight_only`) passes its junctions
    on the side of the nearest decision after it that names one (the first token of the next clause
    that names a side), else of the nearest one before it, else left."""
    named = [names_side(c) and bool(t) for c, t in zip(clauses, toks)]
    out = list(toks)
    for i, (c, t) in enumerate(zip(clauses, toks)):
        if not t or not straight_only(c) or not all(x.startswith(("N", "TN")) for x in t):
            continue
        after = next((toks[j][0] for j in range(i + 1, len(toks)) if named[j]), None)
        before = next((toks[j][-1] for j in range(i - 1, -1, -1) if named[j]), None)
        ref = after or before
        side = ref[-1] if ref else DEFAULT_STRAIGHT_SIDE
        out[i] = tuple(x[:-1] + side for x in t)
    return out
