"""Instruction -> Table I encoding, with the packaged checkpoint; the entry point other stages use.

    from kitti_lang.language.encode import NaturalLanguageEncoder
    nle = NaturalLanguageEncoder.load()             # the checkpoint shipped in the package
    nle.encode("take the second right and then third left")   # ('NR', 'R', 'NL', 'NL', 'L')

An instruction that names no behaviour is refused (:class:`NoBehaviourError`, or ``error`` set in
:meth:`encode_many`), never turned into an invented route. It is refused when

* it has no words at all (empty, only punctuation or numbers);
* the rule parser (:mod:`kitti_lang.language.rules`) finds no behaviour word in it (no side, no
  "straight", no skip, no junction it passes) -- gibberish, chit-chat, "your destination is on the left";
* the model itself answers with an empty encoding (it was trained to, on such instructions).

``engine="rules"`` uses the rule parser instead of the model (a reference, not the paper's method).
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Literal

from kitti_lang.errors import KittiLangError
from kitti_lang.language import rules
from kitti_lang.language.text import split_words

Engine = Literal["model", "rules"]


class NoBehaviourError(KittiLangError):
    """The instruction names no driving behaviour the encoder can express."""

    def __init__(self, instruction: str, reason: str):
        self.instruction = instruction
        self.reason = reason
        shown = instruction if len(instruction) <= 60 else instruction[:57] + "..."
        super().__init__(f"no driving behaviour found in {shown!r} ({reason}); say which turn to take, "
                         "e.g. 'take the second left' or 'go straight at the junction, then turn right'")


@dataclass(frozen=True)
class EncodeResult:
    instruction: str
    encoding: tuple[str, ...] | None
    error: str | None = None
    #: the model's probability of its whole output sequence (None for the rule engine / errors)
    confidence: float | None = None

    @property
    def ok(self) -> bool:
        return self.error is None

    def as_json(self) -> dict:
        if self.error is not None:
            return {"instruction": self.instruction, "error": self.error}
        return {"instruction": self.instruction, "encoding": list(self.encoding or ())}


def default_checkpoint_dir() -> Path:
    return Path(str(resources.files("kitti_lang") / "resources" / "models" / "nle"))


class NaturalLanguageEncoder:
    """The NLE: the trained seq2seq model (default) or the rule parser, plus the no-behaviour check."""

    def __init__(self, model=None, vocab=None, meta: dict | None = None, engine: Engine = "model", beam: int = 1):
        if engine == "model" and (model is None or vocab is None):
            raise KittiLangError("NaturalLanguageEncoder(engine='model') needs a model; use NaturalLanguageEncoder.load()")
        self.model, self.vocab, self.meta = model, vocab, meta or {}
        self.engine: Engine = engine
        self.beam = beam
        self._one = None  # numpy greedy decoder for small requests, built on first use

    @classmethod
    def load(cls, checkpoint: str | Path | None = None, engine: Engine = "model", beam: int = 1,
             threads: int = 1) -> "NaturalLanguageEncoder":
        if engine == "rules":
            return cls(engine="rules", beam=beam)
        import torch

        from kitti_lang.language.train import load_checkpoint

        torch.set_num_threads(threads)
        model, vocab, meta = load_checkpoint(checkpoint or default_checkpoint_dir())
        return cls(model, vocab, meta, engine="model", beam=beam)

    def encode(self, instruction: str) -> tuple[str, ...]:
        """One instruction -> tokens; raises :class:`NoBehaviourError`."""
        r = self.encode_many([instruction])[0]
        if r.error is not None:
            raise NoBehaviourError(instruction, r.error)
        return r.encoding or ()

    def encode_many(self, instructions: list[str]) -> list[EncodeResult]:
        results: list[EncodeResult | None] = [None] * len(instructions)
        todo: list[int] = []
        parsed: list[rules.ParseResult | None] = [None] * len(instructions)
        for i, text in enumerate(instructions):
            words = split_words(text)
            if not any(w.isalpha() for w in words):
                results[i] = EncodeResult(text, None, "the instruction has no words")
                continue
            parsed[i] = rules.parse_words(words)  # = rules.parse(text), without splitting the text again
            if not parsed[i].mentions_behaviour:
                results[i] = EncodeResult(text, None, "it names no turn, side or junction to pass")
            else:
                todo.append(i)
        if self.engine == "rules":
            for i in todo:
                toks = parsed[i].tokens  # type: ignore[union-attr]
                results[i] = EncodeResult(instructions[i], toks, None if toks else "the rule parser found no behaviour")
        elif todo:
            decoded = self._decode([instructions[i] for i in todo])
            for i, (toks, d) in zip(todo, decoded):
                if toks:
                    results[i] = EncodeResult(instructions[i], toks, None, d.prob)
                else:
                    results[i] = EncodeResult(instructions[i], None, "the model found no behaviour")
        return [r for r in results if r is not None]

    #: up to this many instructions are decoded one by one in numpy (GreedyOne); more go through torch
    #: in batches, which is cheaper per instruction from about this size on
    ONE_BY_ONE_MAX = 8

    def _decode(self, texts: list[str]):
        """-> (tokens, Decoded) per text. Greedy decoding of a few texts uses the numpy decoder (same
        encodings as the torch one, without torch's per-op overhead); beams and batches use torch."""
        from kitti_lang.language.model import TGT_ITOS, GreedyOne
        from kitti_lang.language.train import decode_texts

        if self.beam > 1 or len(texts) > self.ONE_BY_ONE_MAX or not self.model.cfg.input_feeding:
            return decode_texts(self.model, self.vocab, texts, beam=self.beam)
        if self._one is None:
            self._one = GreedyOne(self.model)
        out = []
        for t in texts:
            d = self._one.decode(self.vocab.ids(self.vocab.words(t)))
            out.append((tuple(TGT_ITOS[j] for j in d.ids), d))
        return out
