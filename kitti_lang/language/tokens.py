"""The eight behaviour tokens of the paper's Table I and every convention for producing them.

Tokens (the replay's token pointer consumes them one junction at a time):

    L    take the first left                 R    take the first right
    NL   not left: go straight where a left is available
    NR   not right: go straight where a right is available
    TL   take the first left at the traffic signal
    TR   take the first right at the traffic signal
    TNL  not left at the traffic signal (go straight through it)
    TNR  not right at the traffic signal

Conventions (shared by the corpus generator, the rule parser and so by the trained model):

1. Ordinals count junctions that offer the named side. "Take the Nth left" = (N-1) x NL, then L.
   "Turn left at the Nth junction / crossroad / intersection" means the same: (N-1) x NL, then L.
   "first", "next", "1st", "the left" all mean N = 1. "2nd" = "second" = N 2, and so on.
2. Signals: "the Nth left at the traffic light(s)" and "left at the Nth traffic light" are both
   (N-1) x TNL, then TL. "Keep going till you see the signal and turn left" is TL.
   "Turn left after the lights" passes the signal first: TNL, then L.
3. Skipping: "skip / ignore / pass / miss / don't take the first (K) left(s)" = K x NL. What follows is
   counted from the start when it is an ordinal ("skip the first right and take the second" = NR R) and
   from the skipped ones when it is "next" / "the next one" ("skip the first right, take the next one"
   = NR R). The same holds after going straight through junctions of the same kind: "go through the
   first junction and turn left at the second (one)" = NL L; "pass two sets of lights and turn left at
   the third" = TNL TNL TL. A trailing correction such as "take the second right, not the first one"
   adds nothing.
4. Going straight through a junction whose skipped side is not named ("go straight at the next
   junction", "cross two intersections", "go through the lights") emits N? / TN? where the side ? is
   the nearest side named after it in the instruction (by a turn or a skip); if none follows, the
   nearest side named before it; if the instruction names no side at all, left. Examples: "keep moving
   straight on the crossroads and then take a right" = NR R; "go straight at the signal, then turn
   left" = TNL L; "cross the junction, then don't turn left at the lights" = NL TNL.
5. Travel phrases name no junction decision and emit nothing: "follow the road", "continue until the
   end of the road", "go straight until the junction", "keep going straight till you see the signal".
   "Continue until the end of the road and turn right" = R. "Go straight, then turn left" = L.
   Exception: an instruction that is only "go straight" / "keep straight" (no turn, no junction named)
   means "go straight at the next junction": NL (rule 4's default side).
6. Arrival and filler emit nothing: "your destination is on the right", "park on the left", "then
   stop", "please", "thanks". Sides named there are not turns.
7. An instruction that names no behaviour at all (empty, gibberish, only filler or travel) is an error,
   never an invented route (see :func:`kitti_lang.language.encode.NaturalLanguageEncoder`).
8. Encodings have 1 to 15 tokens (the paper's range; one token = one junction decision). The generator
   writes no longer plan, and the encoder refuses an instruction with more decisions (or more than 200
   words) with an error, never a cut encoding.
9. Repetition repeats the whole decision: "turn left twice" / "take two lefts" / "left three times" =
   L L (L); "turn right at the next two sets of lights" = TR TR; "turn left, then left again" = L L.
10. A list of passed turns is one skip: "go past the first left and the second left and then turn at the
    third left" = NL NL L (the ordinal after it counts from the start, rule 3); "go through the first and
    second junctions and turn right at the third" = NR NR R. "Without turning" goes straight: "drive
    through the first signal without turning right" = TNR; "go through two junctions without turning"
    = N? N? (side by rule 4). "Left number three" = "junction number three, left" = the third left.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

TOKENS: tuple[str, ...] = ("L", "R", "NL", "NR", "TL", "TR", "TNL", "TNR")
MEANING: dict[str, str] = {
    "L": "take the first left",
    "R": "take the first right",
    "NL": "not left: go straight where a left is available",
    "NR": "not right: go straight where a right is available",
    "TL": "take the first left at the traffic signal",
    "TR": "take the first right at the traffic signal",
    "TNL": "not left at the traffic signal",
    "TNR": "not right at the traffic signal",
}
MAX_ENCODING_LEN = 15
DEFAULT_STRAIGHT_SIDE: "Side" = "L"

Side = Literal["L", "R"]


@dataclass(frozen=True)
class Step:
    """One junction-level decision before expansion into tokens.

    ``kind="turn"``: pass ``skips`` junctions offering ``side`` straight, then turn to ``side``.
    ``kind="straight"``: go straight through ``skips`` junctions (>= 1); ``side=None`` means the skipped
    side is not named and is resolved by convention 4.
    ``signal``: the junctions are traffic signals (T-tokens).
    """

    kind: Literal["turn", "straight"]
    side: Side | None
    skips: int = 0
    signal: bool = False

    def __post_init__(self):
        if self.kind == "turn" and self.side is None:
            raise ValueError("a turn needs a side")
        if self.kind == "straight" and self.skips < 1:
            raise ValueError("a straight step passes at least one junction")
        if self.skips < 0:
            raise ValueError("skips must be >= 0")


def strip_signal(token: str) -> str:
    """The token without its signal condition: TL -> L, TNR -> NR, NL -> NL."""
    return token[1:] if token.startswith("T") else token


SIDE: dict[str, str] = {"L": "left", "NL": "left", "R": "right", "NR": "right"}  # the side a token is about
ASKS_FOR: dict[str, str] = {"L": "left", "R": "right", "NL": "straight", "NR": "straight"}  # the branch it takes


def side_of(token: str) -> str:
    """The side (``left`` / ``right``) a token is about: the side turned to (L, TR) or passed (NL, TNR)."""
    return SIDE[strip_signal(token)]


def branch_asked(token: str) -> str:
    """The branch a token takes at a junction that offers its side: ``left`` / ``right`` (turns) or ``straight``."""
    return ASKS_FOR[strip_signal(token)]


def _tok(side: str, straight: bool, signal: bool) -> str:
    return ("T" if signal else "") + ("N" if straight else "") + side


def resolve_sides(steps: list[Step] | tuple[Step, ...]) -> list[Step]:
    """Give every straight step with an unnamed side its side by convention 4."""
    named = list(steps)
    out = list(steps)
    for i, st in enumerate(named):
        if st.side is not None:
            continue
        side = next((s.side for s in named[i + 1 :] if s.side is not None), None)
        if side is None:
            side = next((s.side for s in reversed(named[:i]) if s.side is not None), None)
        out[i] = Step(st.kind, side or DEFAULT_STRAIGHT_SIDE, st.skips, st.signal)
    return out


def steps_to_tokens(steps: list[Step] | tuple[Step, ...]) -> tuple[str, ...]:
    """Expand decisions into Table I tokens (conventions 1-4)."""
    toks: list[str] = []
    for st in resolve_sides(steps):
        toks += [_tok(st.side, True, st.signal)] * st.skips
        if st.kind == "turn":
            toks.append(_tok(st.side, False, st.signal))
    return tuple(toks)


def check_encoding(tokens) -> tuple[str, ...]:
    """Validate a token sequence; raises ValueError naming the bad token."""
    tokens = tuple(tokens)
    for t in tokens:
        if t not in TOKENS:
            raise ValueError(f"unknown behaviour token {t!r}; expected one of {' '.join(TOKENS)}")
    return tokens
