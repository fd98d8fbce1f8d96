"""Constructions: ways of saying one or several junction decisions that go beyond one step template.

A *construction* is a syntactic pattern with its own meaning rule, independent of the exact words:
repetition ("turn left twice", "take two lefts", "left three times", "left, then left again"),
ordinals said as numbers ("left at junction number three"), lists of passed turns ("go past the first
left and the second left and then turn at the third left"), a skip followed by an ordinal counted from
the start ("skip the first left and take the third one"), and going through junctions "without
turning". Each one applies to a run of decisions of a plan (:class:`~kitti_lang.language.tokens.Step`)
and says how many of them it covers; its templates use the corpus generator's slots, plus

    {rc}         the repetition count ("two", "3", ...)
    {passlist}   the passed turns of one side ("the first left and the second left")
    {passlistj}  the passed junctions ("the first and second junctions")

Some constructions are **held out** (:data:`HELDOUT_CONSTRUCTIONS`): the training, validation and test
splits never use them; the ``heldout_constructions`` split uses one in every instruction. They are made
of words and ideas the model sees elsewhere (a repetition, a signal, "number three", a list of passed
junctions) combined in a way it never sees:

    repeat_signal     "turn left at the next two sets of lights"  (TL TL)   -- repetition x signal
    side_number       "take left number three"                    (NL NL L) -- "number" on a side
    pass_list_junc    "go through the first and second junctions and turn right at the third"  (NR NR R)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from kitti_lang.language.tokens import Step

MAX_REPEAT = 4  # "turn left four times" at most


def _first_turn(st: Step, signal: bool) -> bool:
    return st.kind == "turn" and st.skips == 0 and st.signal == signal


def _nth_turn(st: Step, lo: int, hi: int) -> bool:
    return st.kind == "turn" and not st.signal and lo <= st.skips + 1 <= hi


def _run(plan: list[Step], i: int) -> int:
    """How many steps from ``i`` on equal ``plan[i]`` (capped at MAX_REPEAT)."""
    r = 1
    while i + r < len(plan) and plan[i + r] == plan[i] and r < MAX_REPEAT:
        r += 1
    return r


@dataclass(frozen=True)
class Construction:
    name: str
    #: (plan, index) -> how many steps from index the construction covers (0: it does not apply)
    covers: Callable[[list[Step], int], int]
    templates: tuple[str, ...]

    @property
    def held(self) -> bool:
        return self.name in HELDOUT_CONSTRUCTIONS


def _repeat(signal: bool, exactly: int | None = None) -> Callable[[list[Step], int], int]:
    def covers(plan: list[Step], i: int) -> int:
        if not _first_turn(plan[i], signal):
            return 0
        r = _run(plan, i)
        if r < 2:
            return 0
        return exactly if exactly is not None else r

    return covers


def _one(pred: Callable[[Step], bool]) -> Callable[[list[Step], int], int]:
    return lambda plan, i: 1 if pred(plan[i]) else 0


CONSTRUCTIONS: tuple[Construction, ...] = (
    Construction("repeat_twice", _repeat(False, 2), (
        "{turnv} {side} twice", "{take} {det} {side} twice", "{turnv} {side} twice in a row", "{side} twice",
        "{take} the next {side}(,|) twice", "{turnv} {side} two times", "go {side} and then {side} again",
    )),
    Construction("repeat_times", _repeat(False), (
        "{turnv} {side} {rc} times", "{take} {det} {side} {rc} times", "{side} {rc} times",
        "{turnv} {side} {rc} times in a row", "{take} the next {side} {rc} times", "make a {side} {rc} times",
    )),
    Construction("repeat_plural", _repeat(False), (
        "{take} {rc} {side}s", "{take} the next {rc} {side}s", "make {rc} {side} turns",
        "{turnv} {side} at the next {rc} {juncs}", "{take} {rc} {side}s in a row", "{rc} {side}s",
        "{take} {rc} {side}s one after the other", "{turnv} {side} at each of the next {rc} {juncs}",
    )),
    Construction("repeat_again", _repeat(False, 2), (
        "{turnv} {side}(,| and) then {side} again", "{take} a {side} and then another {side}",
        "{turnv} {side} and then {turnv} {side} again", "{take} {det} {side}, and another {side} straight after",
        "{side}, and {side} again", "{turnv} {side} and at the next {junc1} {side} again",
    )),
    Construction("repeat_signal", _repeat(True), (
        "{turnv} {side} at the next {rc} {sigs}", "[c2] {turnv} {side} at the {sig1} twice",
        "at the next {rc} {sigs}(,|) {turnv} {side}", "{turnv} {side} at each of the next {rc} {sigs}",
        "{take} {det} {side} at {rc} {sigs} in a row", "[c2] {take} {det} {side} at the {sig1}, two times",
    )),
    Construction("junction_number", _one(lambda s: _nth_turn(s, 2, 6)), (
        "{turnv} {side} at {junc1} number {nc}", "at {junc1} number {nc}(,|) {turnv} {side}",
        "{take} the {side} at {junc1} number {nc}", "{take} {det} {side} at the {junc1} number {nc}",
        "when you get to {junc1} number {nc}(,|) {turnv} {side}",
    )),
    Construction("side_number", _one(lambda s: _nth_turn(s, 2, 6)), (
        "{take} {side} number {nc}", "{take} the {side} (turn|) number {nc}", "{side} number {nc}",
        "go for {side} number {nc}",
    )),
    Construction("pass_list", _one(lambda s: _nth_turn(s, 2, 4)), (
        "{passv} {passlist}(,| and) (then|) {turnv} {side} at the {ord}( one|)",
        "{passv} {passlist} and (then|) turn at the {ord} {side}", "{passv} {passlist}, {take} the {ord}( one| {side}|)",
        "{passv} {passlist} and {take} the {ord} {side}",
    )),
    Construction("pass_list_junc", _one(lambda s: _nth_turn(s, 3, 4)), (
        "{passvj} {passlistj}(,| and) (then|) {turnv} {side} at the {ord}( one|)",
        "{passvj} {passlistj} and {take} the {side} at the {ord}( one| {junc1}|)",
        "{passvj} {passlistj}, then {take} {det} {side} at the {ord}",
    )),
    Construction("skip_then_ordinal", _one(lambda s: _nth_turn(s, 3, 5)), (
        "{skipv} the first {side}(,| and) {take} the {ord}( one|)", "{skipv} the first {side} and {turnv} at the {ord} one",
        "{skipv} the first {side}, then {take} the {ord} {side}",
    )),
    Construction("without_turning", _one(lambda s: s.kind == "straight" and s.side is None), (
        "[c1] go through the {next} {placek} without turning", "[c2+] drive through {kc} {placesk} without turning",
        "[c1] cross the {placek} without turning", "[c2+] pass {kc} {placesk} without turning",
        "[c1] drive through the first {placek} without turning",
    )),
    Construction("without_turning_side", _one(lambda s: s.kind == "straight" and s.side is not None), (
        "[c1] go through the {next} {placek} without turning {side}", "[c1] drive through the first {placek} without turning {side}",
        "[c2+] pass {kc} {placesk} without turning {side}", "[c1] {straight} at the {placek} without turning {side}",
        "[c1] cross the {placek} without turning {side}", "[c2+] go through the next {kc} {placesk} without turning {side}",
    )),
)

BY_NAME: dict[str, Construction] = {c.name: c for c in CONSTRUCTIONS}
HELDOUT_CONSTRUCTIONS: frozenset[str] = frozenset({"repeat_signal", "side_number", "pass_list_junc"})

PASS_VERBS = ["go past", "drive past", "pass", "skip", "ignore", "don't take", "miss", "drive by"]
PASS_VERBS_JUNC = ["go through", "pass", "cross", "drive through", "go straight through", "don't turn at",
                   "go straight at"]


def pass_list(side_word: str, n: int, choice) -> str:
    """The n - 1 passed turns before the nth: 'the first left and the second left'."""
    s = side_word
    if n == 2:
        return choice([f"the first {s}", f"the first {s} turn"])
    if n == 3:
        return choice([f"the first {s} and the second {s}", f"the first and the second {s}",
                       f"the first and second {s}s", f"the first {s}, the second {s}"])
    return choice([f"the first, second and third {s}s", f"the first {s}, the second {s} and the third {s}",
                   f"the first, the second and the third {s}"])


def pass_list_junc(n: int, junc1: str, juncs: str, choice) -> str:
    """The n - 1 passed junctions (n >= 3): 'the first and second junctions'."""
    if n == 3:
        return choice([f"the first and second {juncs}", f"the first and the second {junc1}",
                       f"the first {junc1} and the second one", f"the first {junc1} and the second {junc1}"])
    return choice([f"the first, second and third {juncs}", f"the first, the second and the third {junc1}"])


def applicable(plan: list[Step], i: int, held: bool | None) -> list[tuple[Construction, int]]:
    """Constructions that can say plan[i:], with the number of steps each covers; ``held``: only
    held-out ones (True), only training ones (False), any (None)."""
    out = []
    for c in CONSTRUCTIONS:
        if held is not None and c.held != held:
            continue
        k = c.covers(plan, i)
        if k:
            out.append((c, k))
    return out
