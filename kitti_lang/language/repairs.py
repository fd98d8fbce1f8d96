"""Spoken repairs of a normalised word list (:func:`kitti_lang.language.text.split_words`), which the rule parser
and the model read alike: a direction the speaker corrects is replaced by the correction (:func:`corrections`:
"turn left at the lights, sorry, right"), a direction repeated to confirm it is said once (:func:`confirmations`:
"third left, yeah"; :func:`restatements`: "i repeat: left at the lights"), and a question tag is no side
(:func:`question_tags`: "..., right?").
"""

from __future__ import annotations

from kitti_lang.language.text import COUNT_WORDS, ORDINAL_WORDS


#: what a speaker says before correcting the direction just given ("left, no wait, right"), longest first
_CORRECTION_MARKS: tuple[tuple[str, ...], ...] = (
    ("sorry", ",", "i", "mean"), ("sorry", "i", "mean"), ("no", ",", "sorry"), ("no", "sorry"), ("no", ",", "wait"),
    ("no", "wait"), ("wait", ",", "no"), ("wait", "no"), ("or", "rather"), ("actually", ",", "no", ","),
    ("actually", "no", ","), ("actually", "no"), ("no", ","), ("edit", ":"), ("correction", ":"), ("make", "that"),
    ("scratch", "that", ","), ("scratch", "that"), ("oops", ","), ("sorry", ",", "i", "meant"), ("sorry", "i", "meant"),
    ("i", "meant"), ("i", "tell", "a", "lie", ","), ("hang", "on", ","), ("or", "actually", ","),
    ("no", ",", "hang", "on", ","), ("no", "hang", "on", ","), ("no", ",", "hold", "on", ","), ("no", "hold", "on", ","),
    ("hold", "on", ","), ("no", ",", "i", "tell", "a", "lie", ","), ("no", ",", "actually", ","), ("or", ",", "no", ","),
    ("no", ",", "scratch", "that", ","), ("or", ",", "on", "second", "thought", ","), ("on", "second", "thought", ","),
    ("i've", "changed", "my", "mind", ":"), ("i've", "changed", "my", "mind", ","), ("changed", "my", "mind", ","),
    ("sorry",))  # not "i mean" alone: a filler as often ("..., i mean, bear left at the first chance")
_CORRECTION_FIRST = frozenset(c[0] for c in _CORRECTION_MARKS)
_CORRECTION_MARKS_LONGEST = tuple(sorted(_CORRECTION_MARKS, key=lambda c: -len(c)))  # "no, hang on," before "no,"
#: the marks by their first word, longest first (the loop looks only at those that can start at a word)
_CORRECTION_MARKS_BY_FIRST: dict[str, tuple[tuple[str, ...], ...]] = {
    w: tuple(c for c in _CORRECTION_MARKS_LONGEST if c[0] == w) for w in _CORRECTION_FIRST}
_CLAUSE_ENDS = frozenset({".", ",", ";", "!", "?", ":", "then", "and"})
_SIDES = frozenset({"left", "right", "lefts", "rights"})
_ORDINALS = frozenset(ORDINAL_WORDS) | {"next"}


_QUESTION_WORDS = frozenset({"is", "are", "how", "what", "what's", "where", "where's", "which", "who", "when", "do",
                             "does", "have", "has", "can", "could", "should", "shall", "will", "would", "did", "was"})
_TURN_OR_PLACE = frozenset({"turn", "take", "go", "make", "hang", "head", "bear", "veer", "steer", "swing", "get",
                            "junction", "intersection", "crossroads", "crossroad", "lights", "light", "signal",
                            "signals", "corner", "turning", "next"}) | frozenset(ORDINAL_WORDS)


#: "take the second right?": the turn asked for, not a question tag ("..., right?")
_RIGHT_AS_NOUN_AFTER = frozenset(ORDINAL_WORDS) | {"the", "a", "next", "your", "take", "turn", "go", "make", "hang",
                                                   "then"}  # "so it's left, right and then right?": a read-back


def _questions(words: list[str]) -> list[str]:
    """A question that names no turn, place or ordinal ("is this the right road?", "how much fuel have we got
    left?") names no side either: its "left" and "right" are left out."""
    out = list(words)
    start = 0
    for q in [i for i, w in enumerate(out) if w == "?"]:
        s = start
        while s < q and out[s] in (",", "so", "and", "but", "um", "oh", "ok", "okay"):
            s += 1
        sent = out[s:q]
        if sent and sent[0] in _QUESTION_WORDS and not set(sent) & _TURN_OR_PLACE:
            for j in range(s, q):
                if out[j] in ("left", "right"):
                    out[j] = "over" if out[j] == "left" else "correct"
        start = q + 1
    return out


def question_tags(words: list[str]) -> list[str]:
    """"take the second left, right? and then ..." / "is that right?": a "right" before a question mark asks, it
    names no side; it is left out, and so is the "right" of "right you are" (yes). So is a doubt the speaker raises and answers ("left at the lights. or is it
    right? no, left"): a question that opens with "or" after the end of a clause."""
    if words[:3] == ["right", "you", "are"] or words[:3] == ["right", "then", ","]:  # "right you are": yes
        words = words[1:]
    if "?" not in words:
        return words
    words = _questions(words)
    out = [w for i, w in enumerate(words) if not (w == "right" and i + 1 < len(words) and words[i + 1] == "?"
                                                  and not (i and words[i - 1] in _RIGHT_AS_NOUN_AFTER))]
    # a read-back's last turn before the question mark ("... and then right?"): the mark ends the clause
    out = ["." if w == "?" and i > 1 and out[i - 1] in ("left", "right") and out[i - 2] in ("then", "and") else w
           for i, w in enumerate(out)]
    i = 1
    while i < len(out):
        if out[i] == "or" and out[i - 1] in (".", ",", ";", "!", "?") and "?" in out[i:]:
            q = out.index("?", i)
            if q - i <= 5:  # "or is it right?", "or the third?"
                del out[i : q + 1]
                continue
        i += 1
    return out


#: words that make a piece a direction (not an aside)
_DIRECTION_WORDS = frozenset({"left", "right", "straight", "through", "next", "lights", "light", "junction", *ORDINAL_WORDS})


def corrections(words: list[str]) -> list[str]:
    """A direction the speaker corrects, replaced by the correction: "turn left at the lights. sorry, i mean right
    at the lights" -> "turn left at the lights" gone, "right at the lights" kept; "take the first left, no wait,
    the first right" -> "the first right"; "turn right at the second light, sorry, the third light" -> "turn right
    at the third light" (a correction that names no side replaces the ordinal). The marks are
    :data:`_CORRECTION_MARKS` after the end of a clause that names a side or an ordinal; other words are not
    changed."""
    if not _CORRECTION_FIRST.intersection(words):
        return restatements(confirmations(words))
    out = list(words)
    m = 1
    while m < len(out):
        mark = next((c for c in _CORRECTION_MARKS_BY_FIRST.get(out[m], ()) if tuple(out[m : m + len(c)]) == c), None)
        after = out[m + len(mark)] if mark is not None and m + len(mark) < len(out) else ""
        if mark is None or out[m - 1] not in _CLAUSE_ENDS - {"then", "and"} and not (mark == ("sorry",) and after == ","):
            m += 1
            continue
        pe = m
        while pe > 0 and (out[pe - 1] in _CLAUSE_ENDS or out[pe - 1] == "or"):  # the corrected clause ends before the
            pe -= 1  # marks ("go right at the next junction, or, no, sorry, left")
        if set(out[pe:m]) & {"then", "and"}:  # "turn left then, i mean, take the second right": on to the next
            m += 1
            continue
        ps = pe
        while ps > 0 and out[ps - 1] not in _CLAUSE_ENDS:
            ps -= 1
        rs = m + len(mark)
        while rs < len(out) and out[rs] == ",":
            rs += 1
        re_ = rs
        while re_ < len(out) and out[re_] not in _CLAUSE_ENDS:
            re_ += 1
        for _ in range(2):  # an aside between the marks and the correction: "sorry, i always mix them up, left at ..."
            if set(out[rs:re_]) & _DIRECTION_WORDS or re_ >= len(out) or out[re_] != ",":
                break
            nxt = re_
            while nxt < len(out) and out[nxt] == ",":
                nxt += 1
            end = nxt
            while end < len(out) and out[end] not in _CLAUSE_ENDS:
                end += 1
            if not set(out[nxt:end]) & (_SIDES | {"straight", "through"}):
                break
            rs, re_ = nxt, end
        before, repl = out[ps:pe], out[rs:re_]
        if mark == ("no", ",") and set(repl) & {"not", "don't", "never"}:  # "the second right, no, not the first"
            m += 1
            continue
        if not repl or not set(before) & (_SIDES | _ORDINALS | {"straight", "through"}):
            m += 1
            continue
        bare = [w for w in repl if w not in ("the", "a", "to")]
        if len(bare) == 1 and bare[0] in _SIDES and set(before) & _SIDES:  # "the second left, sorry, right"
            at = max(i for i, w in enumerate(before) if w in _SIDES)
            fixed = before[:at] + bare + before[at + 1 :]
            out[ps:re_] = fixed
            m = ps + len(fixed)
        elif set(repl) & _SIDES or set(repl) & {"straight", "through"}:  # a whole direction: it replaces the one before
            out[ps:re_] = repl
            m = ps + len(repl)
        elif set(repl) & _ORDINALS and set(before) & _ORDINALS:  # the ordinal only: "sorry, the third light"
            new = next(w for w in repl if w in _ORDINALS)
            at = max(i for i, w in enumerate(before) if w in _ORDINALS)
            if new == "next" and before[at] in ORDINAL_WORDS[:-1]:  # "the first left, no, the one after": the second
                new = ORDINAL_WORDS[ORDINAL_WORDS.index(before[at]) + 1]
            fixed = before[:at] + [new] + before[at + 1 :]
            out[ps:re_] = fixed
            m = ps + len(fixed)
        else:
            m += 1
    return restatements(confirmations(out))


_CONFIRM = frozenset({"yes", "yeah", "yep", "yup", "definitely", "exactly", "correct", "sure", "repeat"})
_CONFIRM_FILLER = _CONFIRM | {"no", "or", "oh", "ok", "okay", "so", "um", "uh", "the", "a", "i", "think", "it's", "one",
                              "take", "turn"}
_UNIT_ENDS = frozenset({".", ",", ";", "!", "?", ":"})


def _direction(units: list[list[str]]) -> tuple[str | None, str | None]:
    """The last ordinal and the last side named in these units."""
    ws = [w for u in units for w in u]
    side = next((w for w in reversed(ws) if w in ("left", "right")), None)
    ordinal = next((w for w in reversed(ws) if w in _ORDINALS), None)
    return ordinal, side


def confirmations(words: list[str]) -> list[str]:
    """A direction the speaker repeats to confirm it ("take the third left. third left, yeah."; "it might be the
    third right. yes, the third right"; "no, left, definitely left") is said once: a piece between punctuation
    marks that holds a confirming word (yes, yeah, definitely, ...), or is followed by a piece of such words only,
    and otherwise names just the ordinal and side named last before it, is left out. Repetition in words
    ("left again", "twice", "then left") is not a confirmation and is kept."""
    if not _CONFIRM.intersection(words):
        return words
    units: list[list[str]] = [[]]
    for w in words:
        units[-1].append(w)
        if w in _UNIT_ENDS:
            units.append([])
    keep = [True] * len(units)
    for i, u in enumerate(units):
        body = [w for w in u if w not in _UNIT_ENDS]
        if not body or i == 0:
            continue
        nxt = [w for w in units[i + 1] if w not in _UNIT_ENDS] if i + 1 < len(units) else []
        prev = [w for w in units[i - 1] if w not in _UNIT_ENDS]
        confirmed = bool(_CONFIRM.intersection(body)) or any(
            p and set(p) <= _CONFIRM_FILLER and bool(_CONFIRM.intersection(p)) for p in (nxt, prev))
        content = [w for w in body if w not in _CONFIRM_FILLER]
        if not confirmed or not content or not set(content) <= _ORDINALS | {"left", "right"}:
            continue
        before = [units[j] for j in range(i) if keep[j]]
        if "left" not in content and "right" not in content or _direction([content]) != _direction(before):
            continue
        keep[i] = False
        for j, p in ((i + 1, nxt), (i - 1, prev)):  # and the "yes" / "yeah" that said so
            if p and set(p) <= _CONFIRM_FILLER and _CONFIRM.intersection(p):
                keep[j] = False
    if all(keep):
        return words
    out = [w for u, k in zip(units, keep) if k for w in u]
    return out


#: what says that the words after it (or, said after a piece, the piece) repeat what was said ("left at the lights
#: then right. i repeat: left at the lights, then right"; "through the signal i said, then right")
_RESTATE_MARKS: tuple[tuple[str, ...], ...] = (
    ("did", "you", "hear", "me"), ("like", "i", "said"), ("i", "say", "again"), ("i'll", "say", "that", "again"),
    ("say", "that", "again"), ("i", "repeat"), ("i", "said"),
    ("that", "is"), ("yes",), ("repeat",))
_RESTATE_SAME = {"lights": "signal", "light": "signal", "signals": "signal", "stoplight": "signal",
                 "traffic": "", "set": "", "sets": "", "of": "", "junctions": "junction", "intersection": "junction",
                 "intersections": "junction", "crossroads": "junction", "crossroad": "junction", "corner": "junction",
                 "crossing": "junction", "twice": "two", "times": "", "time": ""}
_RESTATE_KEYS = frozenset({"left", "right", "next", "straight", "through", "past", "again", "signal", "junction",
                           "don't", "not", "skip", "pass", *ORDINAL_WORDS, *COUNT_WORDS})


def _restate_keys(ws: list[str]) -> list[str]:
    out = []
    for w in ws:
        w = _RESTATE_SAME.get(w, w)
        if w in _RESTATE_KEYS:
            out.append(w)
    return sorted(out)


def restatements(words: list[str]) -> list[str]:
    """A direction said again after (or followed by) a mark such as "i repeat", "i said", "yes", "that is", "did you
    hear me?" is said once: the words from the mark (or from the start of the piece the mark ends) to the end of the
    instruction are left out where they name the same sides, ordinals, counts and places as the words just before
    them ("take the second left, i said the second left" = NL L; "turn left twice, i repeat, two times left" = L L)."""
    present = set(words)
    for mark in _RESTATE_MARKS:
        if mark[0] not in present:
            continue
        k = len(mark)
        for m in range(1, len(words) - k + 1):
            if words[m] != mark[0] or tuple(words[m : m + k]) != mark:
                continue
            p = m
            while p > 0 and words[p - 1] in _UNIT_ENDS:
                p -= 1
            after = words[m + k :]
            q = p
            while q > 0 and words[q - 1] not in _UNIT_ENDS:
                q -= 1
            # the words after the mark repeat what came before ("i said the second left"), or the mark ends the
            # piece that repeats it ("through the signal i said, then right")
            tries = [(m, after)]
            if p == m and mark in (("i", "said"), ("like", "i", "said"), ("i", "repeat")):
                tries.append((q, words[q:m] + after))
            for start, rest in tries:
                # the repeat runs to the end, or to a sentence end after which the instruction goes on
                # ("i'll say that again: right at the crossroads. then left")
                ends = [len(rest)] + [j + 1 for j, w in enumerate(rest) if w in (".", ";", "!") and j + 1 < len(rest)]
                for end in ends:
                    keys = _restate_keys([w for w in rest[:end] if w not in _UNIT_ENDS])
                    if not {"left", "right"} & set(keys):
                        continue
                    before = words[:start]
                    while before and before[-1] in _UNIT_ENDS:
                        before = before[:-1]
                    for a in range(len(before) - 1, -1, -1):  # a stretch before that names the same
                        if _restate_keys(before[a:]) == keys and (a == 0 or before[a - 1] in _UNIT_ENDS | {"then", "and"}):
                            tail = rest[end:] if end < len(rest) else (["."] if words[-1:] == ["."] else [])
                            return restatements(before + (["."] if end < len(rest) else []) + tail)
    return words
