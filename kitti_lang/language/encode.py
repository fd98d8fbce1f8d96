"""Instruction -> Table I encoding, with the packaged checkpoint; the entry point other stages use.

    from kitti_lang.language.encode import NaturalLanguageEncoder
    nle = NaturalLanguageEncoder.load()             # the checkpoint shipped in the package
    nle.encode("take the second right and then third left")   # ('NR', 'R', 'NL', 'NL', 'L')

The model reads an instruction clause by clause (:mod:`kitti_lang.language.clauses`: cut at
sequencing words where both sides stand alone, tokens concatenated); ``clauses=False`` reads it whole.

An instruction that names no behaviour is refused (:class:`NoBehaviourError`, or ``error`` set in
:meth:`encode_many`), never turned into an invented route. It is refused when

* it has no words at all (empty, only punctuation or numbers);
* the rule parser (:mod:`kitti_lang.language.rules`) finds no behaviour word in it (no side, no
  "straight", no skip, no junction it passes) -- gibberish, chit-chat, "your destination is on the left";
* the model itself answers with an empty encoding (it was trained to, on such instructions), and the rule
  parser reads no plan in it either (where it does, the rule parser's plan is the answer, ``source`` "rules");
* the rule parser reads no junction decision in it, only a side or a place named in passing ("you'll see the
  hotel on your left"), whatever the model reads (with the fallback on; on the validation splits every
  instruction the rule parser reads so names no behaviour).

An instruction that is too long is refused too (:class:`InstructionTooLongError`, ``error_kind``
"too_long"), never cut: more than :data:`MAX_INSTRUCTION_WORDS` words, or more than
:data:`~kitti_lang.language.tokens.MAX_ENCODING_LEN` junction decisions (read by the rule parser, or
by the model, which decodes one token past the limit to see it).

Every result carries the rule parser's encoding too; :attr:`EncodeResult.disagrees` flags an
instruction where model and rules differ (``kitti-lang encode --json`` prints it as
``disagrees_with_rules``; the replay records it).

Where the two differ and the model is unsure of its own reading (its probability of the whole output below
:data:`RULES_FALLBACK_BELOW`), the encoder answers with the rule parser's encoding instead
(:attr:`EncodeResult.source` is then ``"rules"``, and ``model_encoding`` keeps what the model read): the
model is reliable on phrasings like its training data and unsure, and more often wrong, on others, where the
rule parser's hand-written grammar carries on. Where the model is sure of its clause-by-clause reading and still
disagrees, it reads the instruction once more as a whole; if that reading is the rule parser's, two readings of
three agree and the encoder answers with it (``vote_whole``). Where the instruction holds an ordinal or a count
that the model's vocabulary lacks ("the sixth left": the generator writes up to "fifth"), the rule parser's
encoding is the answer wherever the two differ. ``fallback_below=0, vote_whole=False`` is the bare model.

``engine="rules"`` uses the rule parser instead of the model (a reference, not the paper's method).
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Literal

from kitti_lang.errors import KittiLangError
from kitti_lang.language import rules
from kitti_lang.language.repairs import corrections, question_tags
from kitti_lang.language.text import split_words
from kitti_lang.language.tokens import MAX_ENCODING_LEN

Engine = Literal["model", "rules"]

#: the model's probability of its whole encoding under which the encoder answers with the rule parser's encoding,
#: where the two differ. Chosen on the validation splits only, by ``kitti-lang nle-eval``'s sweep
#: (:func:`~kitti_lang.language.evaluate.fallback_sweep`, :func:`~kitti_lang.language.evaluate.choose_fallback`: the
#: highest mean exact match over val, val_long_plans and the hand-written v3-val; reports/nle.md shows the sweep)
RULES_FALLBACK_BELOW = 0.995
#: counts the model's vocabulary holds but its training corpus rarely says (the shipped checkpoint's, 15,000 training
#: instructions: "five" 39 times, against "four" 1,004 and "three" 1,126): read like an unknown count
RARE_COUNTS = frozenset({"five"})

#: longest instruction the NLE reads, in words and punctuation marks (:func:`~kitti_lang.language.text.split_words`)
MAX_INSTRUCTION_WORDS = 200


class NoBehaviourError(KittiLangError):
    """The instruction names no driving behaviour the encoder can express."""

    def __init__(self, instruction: str, reason: str):
        self.instruction = instruction
        self.reason = reason
        super().__init__(f"no driving behaviour found in {_shown(instruction)!r} ({reason}); say which turn to take, "
                         "e.g. 'take the second left' or 'go straight at the junction, then turn right'")


class InstructionTooLongError(KittiLangError):
    """The instruction is longer than the encoder reads, or describes more decisions than an encoding holds."""

    def __init__(self, instruction: str, reason: str):
        self.instruction = instruction
        self.reason = reason
        super().__init__(f"instruction {_shown(instruction)!r} is too long: {reason}; split the route into "
                         f"instructions of at most {MAX_ENCODING_LEN} junction decisions")


def _shown(text: str) -> str:
    return text if len(text) <= 60 else text[:57] + "..."


@dataclass(frozen=True)
class EncodeResult:
    instruction: str
    encoding: tuple[str, ...] | None
    error: str | None = None
    #: the model's probability of its whole output sequence (None for the rule engine / errors)
    confidence: float | None = None
    #: the rule parser's encoding of the same instruction (the reference the model is checked against)
    rules_encoding: tuple[str, ...] | None = None
    #: "no_behaviour" or "too_long" when the instruction was refused
    error_kind: str | None = None
    #: which reading the encoding is: "model", or "rules" where the model was unsure and the rule parser read
    #: it otherwise (see :data:`RULES_FALLBACK_BELOW`), or the model's whole-instruction reading agreed with the
    #: rule parser; None for the rule engine and refusals
    source: str | None = None
    #: the model's own reading where ``source`` is "rules" (its encoding, or None where it refused)
    model_encoding: tuple[str, ...] | None = None

    @property
    def ok(self) -> bool:
        return self.error is None

    @property
    def disagrees(self) -> bool:
        """True when the model's reading differs from the rule parser's: a sign to check the instruction
        (one of the two is wrong; where the model was unsure the encoding is the rule parser's). Refused
        instructions never disagree: both refuse them."""
        mine = self.model_encoding if self.source == "rules" else self.encoding
        return self.ok and self.rules_encoding is not None and tuple(self.rules_encoding) != tuple(mine or ())

    def as_json(self) -> dict:
        if self.error is not None:
            return {"instruction": self.instruction, "error": self.error}
        out = {"instruction": self.instruction, "encoding": list(self.encoding or ()),
               "rules_encoding": list(self.rules_encoding or ()), "disagrees_with_rules": self.disagrees}
        if self.source is not None:
            out["encoding_from"] = self.source
        if self.source == "rules":
            out["model_encoding"] = list(self.model_encoding) if self.model_encoding is not None else None
        if self.confidence is not None:
            out["model_confidence"] = round(self.confidence, 4)
        return out


def default_checkpoint_dir() -> Path:
    return Path(str(resources.files("kitti_lang") / "resources" / "models" / "nle"))


class NaturalLanguageEncoder:
    """The NLE: the trained seq2seq model (default) or the rule parser, plus the refusal checks
    (no behaviour, too long) and the model-vs-rules disagreement flag."""

    def __init__(self, model=None, vocab=None, meta: dict | None = None, engine: Engine = "model", beam: int = 1,
                 clauses: bool = True, compiled: bool | None = None, fallback_below: float = RULES_FALLBACK_BELOW,
                 vote_whole: bool = True):
        if engine == "model" and (model is None or vocab is None):
            raise KittiLangError("NaturalLanguageEncoder(engine='model') needs a model; use NaturalLanguageEncoder.load()")
        self.model, self.vocab, self.meta = model, vocab, meta or {}
        self.engine: Engine = engine
        self.beam = beam
        #: encode clause by clause (:mod:`kitti_lang.language.clauses`); False reads the whole instruction at once
        self.clauses = clauses
        #: greedy decoding of a few instructions with the numba kernel (language/compiled.py): True always,
        #: False never (the numpy decoder), None (default) from the COMPILE_AFTER-th decoding on, where numba
        #: imports (the same encodings; see :class:`~kitti_lang.language.model.GreedyOne`)
        self.compiled = compiled
        if not 0.0 <= fallback_below <= 1.0:
            raise KittiLangError(f"fallback_below {fallback_below}: expected a probability in [0, 1] (0: never)")
        #: answer with the rule parser's encoding where the model's probability is below this and the two differ
        self.fallback_below = fallback_below
        #: where the model is sure and still disagrees with the rule parser, read the instruction whole too, and
        #: answer with the rule parser's encoding if that reading agrees with it (:meth:`_second_reading`)
        self.vote_whole = vote_whole
        self._one = None  # greedy decoder for small requests (GreedyOne), built on first use
        self._decodings = 0  # GreedyOne calls so far (for compiled=None)
        self._known: set[str] | None = None  # the ordinals and counts the model's vocabulary holds (_blind)

    @classmethod
    def load(cls, checkpoint: str | Path | None = None, engine: Engine = "model", beam: int = 1,
             threads: int = 1, clauses: bool = True, compiled: bool | None = None,
             fallback_below: float = RULES_FALLBACK_BELOW, vote_whole: bool = True) -> "NaturalLanguageEncoder":
        if engine == "rules":
            return cls(engine="rules", beam=beam)
        import torch

        from kitti_lang.language.checkpoint import load_checkpoint

        torch.set_num_threads(threads)
        model, vocab, meta = load_checkpoint(checkpoint or default_checkpoint_dir())
        return cls(model, vocab, meta, engine="model", beam=beam, clauses=clauses, compiled=compiled,
                   fallback_below=fallback_below, vote_whole=vote_whole)

    def encode(self, instruction: str) -> tuple[str, ...]:
        """One instruction -> tokens; raises :class:`NoBehaviourError` or :class:`InstructionTooLongError`."""
        r = self.encode_many([instruction])[0]
        if r.error_kind == "too_long":
            raise InstructionTooLongError(instruction, r.error or "")
        if r.error is not None:
            raise NoBehaviourError(instruction, r.error)
        return r.encoding or ()

    def encode_many(self, instructions: list[str]) -> list[EncodeResult]:
        results: list[EncodeResult | None] = [None] * len(instructions)
        parsed: dict[int, rules.ParseResult] = {}
        split: dict[int, list[str]] = {}
        for i, text in enumerate(instructions):
            results[i] = self._check(i, text, parsed, split)
        todo = [i for i in parsed if results[i] is None]
        if self.engine == "rules":
            for i in todo:
                toks = parsed[i].tokens
                results[i] = EncodeResult(instructions[i], toks, None if toks else "the rule parser found no behaviour",
                                          rules_encoding=toks, error_kind=None if toks else "no_behaviour")
        elif todo:
            for i, (toks, d) in zip(todo, self._decode([instructions[i] for i in todo], [split[i] for i in todo])):
                below = self.fallback_below
                if below > 0 and self._blind(split[i]):
                    below = float("inf")  # a count the model cannot read: the rule parser's reading, where it differs
                results[i] = self._model_result(instructions[i], toks, d.prob, parsed[i].tokens, below)
            if self.vote_whole and self.clauses:
                self._second_reading(results, todo, split)
        return [r for r in results if r is not None]

    def _second_reading(self, results: list, todo: list[int], split: dict[int, list[str]]) -> None:
        """Where the model, sure of its clause-by-clause reading, disagrees with the rule parser, the model reads the
        instruction again as a whole; if that reading is the rule parser's, two readings of three agree and the
        encoder answers with it (``source`` "rules")."""
        from dataclasses import replace

        ask = [i for i in todo if results[i].ok and results[i].source == "model" and results[i].disagrees]
        if not ask:
            return
        clauses, self.clauses = self.clauses, False
        try:
            whole = self._decode([results[i].instruction for i in ask], [split[i] for i in ask])
        finally:
            self.clauses = clauses
        for i, (toks, _) in zip(ask, whole):
            r = results[i]
            if tuple(toks) == tuple(r.rules_encoding):
                results[i] = replace(r, encoding=r.rules_encoding, source="rules", model_encoding=r.encoding)

    def _blind(self, words: list[str]) -> bool:
        """True when the instruction holds an ordinal or a count that the model's vocabulary lacks ("the sixth
        left": the generator writes at most "fifth"), which the model reads as an unknown word and the rule parser
        reads as the number it is."""
        if self._known is None:
            self._known = {w for w in rules.ORDINAL | rules.COUNT if self.vocab.words_of_split([w]) == [w]}
        return any(w in rules.ORDINAL or w in rules.COUNT for w in words if w not in self._known or w in RARE_COUNTS)

    @staticmethod
    def _check(i: int, text: str, parsed: dict, split: dict | None = None) -> EncodeResult | None:
        """The refusals that come before the model; fills ``parsed[i]`` with the rule parse when it gets that far
        (and ``split[i]`` with the text's :func:`~kitti_lang.language.text.split_words`)."""
        words = corrections(question_tags(split_words(text)))  # "left, no wait, right"; "..., right?"
        if split is not None:
            split[i] = words
        if not any(w.isalpha() for w in words):
            return EncodeResult(text, None, "the instruction has no words", error_kind="no_behaviour")
        if len(words) > MAX_INSTRUCTION_WORDS:
            return EncodeResult(text, None, f"{len(words)} words and marks, the encoder reads at most "
                                f"{MAX_INSTRUCTION_WORDS}", error_kind="too_long")
        p = parsed[i] = rules.parse_words(words)  # = rules.parse(text), without splitting the text again
        if not p.mentions_behaviour:
            return EncodeResult(text, None, "it names no turn, side or junction to pass", error_kind="no_behaviour")
        if len(p.tokens) > MAX_ENCODING_LEN:
            return EncodeResult(text, None, f"it describes {len(p.tokens)} junction decisions (rule parser), an "
                                f"encoding holds at most {MAX_ENCODING_LEN}", rules_encoding=p.tokens, error_kind="too_long")
        return None

    @staticmethod
    def _model_result(text: str, toks: tuple[str, ...], prob: float, rules_toks: tuple[str, ...],
                      fallback_below: float = 0.0) -> EncodeResult:
        if rules_toks and toks != rules_toks and (prob < fallback_below or not toks and fallback_below > 0):
            # unsure, and the rule parser reads otherwise; or the model reads no behaviour where the rule parser does
            refused = not toks or len(toks) > MAX_ENCODING_LEN
            return EncodeResult(text, rules_toks, None, prob, rules_encoding=rules_toks, source="rules",
                                model_encoding=None if refused else toks)
        if not toks:
            return EncodeResult(text, None, "the model found no behaviour", rules_encoding=rules_toks,
                                error_kind="no_behaviour")
        if not rules_toks and fallback_below > 0:  # a side named in passing ("you'll see it on your left")
            return EncodeResult(text, None, "it names no junction decision (rule parser), only a side or a place",
                                toks and prob, rules_encoding=rules_toks, error_kind="no_behaviour",
                                model_encoding=tuple(toks))
        if len(toks) > MAX_ENCODING_LEN:
            return EncodeResult(text, None, f"the model reads more than {MAX_ENCODING_LEN} junction decisions in it",
                                rules_encoding=rules_toks, error_kind="too_long")
        return EncodeResult(text, toks, None, prob, rules_encoding=rules_toks, source="model")

    #: up to this many instructions are decoded one by one (GreedyOne); more go through torch
    #: in batches, which is cheaper per instruction from about this size on
    ONE_BY_ONE_MAX = 8
    #: up to this many sources (the clauses of one instruction, with their second readings) are decoded side by
    #: side by GreedyOne; more go through torch in one batch
    SIDE_BY_SIDE_MAX = 32
    #: with compiled=None, the numpy decoder reads the first this many requests: a process that encodes a few
    #: instructions (``kitti-lang encode``, a replay) does not pay numba's import (~0.7 s with a warm cache, a
    #: ~12 s compile without), which the compiled decoder (~1 ms faster per instruction) repays only after
    #: several hundred instructions
    COMPILE_AFTER = 200

    def _decode(self, texts: list[str], split: list[list[str]] | None = None):
        """-> (tokens, Decoded) per text. With ``clauses`` (the default) each instruction is cut into
        clauses (:mod:`kitti_lang.language.clauses`), the clauses are decoded side by side and their
        tokens concatenated; otherwise the whole instruction is one source. Greedy decoding of a few
        texts uses GreedyOne (numba-compiled, or numpy: the torch decoder's encodings without torch's
        per-op overhead); beams and batches use torch."""
        from kitti_lang.language.clauses import clause_sources, decode_clauses, signals_as_junctions
        from kitti_lang.language.model import Decoded

        words = ([self.vocab.words(t) for t in texts] if split is None
                 else [self.vocab.words_of_split(s) for s in split])  # split: the texts' split_words
        if not self.clauses:
            return self._decode_words(words)

        @signals_as_junctions
        def dec(sources):
            return [(toks, d.prob) for toks, d in self._decode_words(sources)]

        pre: list = [None] * len(words)
        if len(words) > self.ONE_BY_ONE_MAX:  # every text's clauses in one batch, then the repairs one by one
            srcs = [clause_sources(w) for w in words]
            flat = iter(dec([c for cs in srcs for c in cs]))
            pre = [[next(flat) for _ in cs] for cs in srcs]
        out = []
        for w, first in zip(words, pre):
            toks, prob = decode_clauses(w, dec, first)
            out.append((tuple(t for part in toks for t in part), Decoded([], prob, prob)))
        return out

    def _compiled_now(self) -> bool | None:
        """GreedyOne's ``compiled`` for the next request: as asked, and with None the numpy decoder (False) until
        COMPILE_AFTER requests, then numba where it imports (None)."""
        if self.compiled is None and self._decodings < self.COMPILE_AFTER:
            return False
        return self.compiled

    def _decode_words(self, words: list[list[str]]):
        """Normalised word lists -> (tokens, Decoded) each."""
        from kitti_lang.language.decode import decode_words
        from kitti_lang.language.model import TGT_ITOS, GreedyOne

        if self.beam > 1 or len(words) > self.SIDE_BY_SIDE_MAX:
            return decode_words(self.model, self.vocab, words, beam=self.beam)
        if self._one is None or self._decodings == self.COMPILE_AFTER and self.compiled is None:
            self._one = GreedyOne(self.model, compiled=self._compiled_now())
        self._decodings += 1
        decs = self._one.decode_many([self.vocab.ids(w) for w in words])
        return [(tuple(TGT_ITOS[j] for j in d.ids), d) for d in decs]
