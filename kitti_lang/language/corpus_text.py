"""The text normalisation of the corpus generator, frozen: how :mod:`kitti_lang.language.corpus` splits a text
into words for its duplicate keys (``corpus._key``) and decides which typos a reader can undo (``_recoverable``).

It is the state of :mod:`kitti_lang.language.text` at commit 7e5d189, where the shipped checkpoint's corpus was
generated and trained on, and it must not change: the generator draws again where a text is a duplicate or a typo is
not recoverable, so any change here moves every later draw, and the corpus regenerated from a checkpoint's config
(``kitti-lang nle-eval``, the tests) would no longer be the one it was trained on; its val and test splits would
then hold training texts. The encoder's own reading (:mod:`kitti_lang.language.text`) evolves freely. A new
corpus version (``CorpusConfig.version``) may use a new frozen copy.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping

NUM = "<num>"

_WORD_RE = re.compile(r"[a-z]+(?:'[a-z]+)?|\d+(?:st|nd|rd|th)?|[.,;:!?]")

ORDINAL_WORDS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth")
COUNT_WORDS = ("one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")
_NUMERAL = {str(i + 1): w for i, w in enumerate(COUNT_WORDS)}
_NUMERAL_ORD = {f"{i + 1}{s}": w for i, w in enumerate(ORDINAL_WORDS) for s in ("st", "nd", "rd", "th")}
_VARIANTS = {
    "dont": "don't", "donot": "don't", "doesnt": "doesn't", "youll": "you'll", "youre": "you're",
    "its": "it's", "thats": "that's", "lets": "let's", "isnt": "isn't", "ur": "your", "u": "you",
    "thru": "through", "til": "till", "until": "until", "nxt": "next", "rt": "right", "lft": "left",
    "straigt": "straight", "strait": "straight", "stright": "straight", "streight": "straight",
    "centre": "center", "metres": "meters", "metre": "meter", "signalised": "signalized",
    "crossroads": "crossroads", "trafficlight": "traffic light", "trafficlights": "traffic lights",
    "stoplights": "stoplights", "2x": "twice",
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
""".split())


#: what a matched word becomes when it is not itself: numerals ("2nd", "3") and spelling variants
_REWRITE: dict[str, tuple[str, ...]] = ({w: tuple(v.split()) for w, v in _VARIANTS.items()} | {w: (v,) for w, v in _NUMERAL.items()}
                                        | {w: (v,) for w, v in _NUMERAL_ORD.items()})


def split_words(text: str) -> list[str]:
    """Lower-cased words and punctuation marks, numerals canonicalised."""
    text = text.lower().replace("\u2019", "'").replace("\u2018", "'").replace("`", "'")
    out: list[str] = []
    rewrite = _REWRITE.get
    for w in _WORD_RE.findall(text):
        r = rewrite(w)
        if r is not None:
            out.extend(r)
        elif w[0].isdigit():  # another number ("11", "25th")
            out.append(NUM)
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

    def fix(self, word: str) -> str | None:
        if word in self.known:
            return word
        if word in self._cache:
            return self._cache[word]
        best = None
        if word.isalpha() and len(word) >= 4:
            k = 2 if len(word) >= 8 else 1
            for d in range(1, k + 1):
                for L in range(len(word) - d, len(word) + d + 1):
                    for w, _ in self._by_len.get(L, ()):
                        if _damerau_at_most(word, w, d):
                            best = w
                            break
                    if best:
                        break
                if best:
                    break
        self._cache[word] = best
        return best
