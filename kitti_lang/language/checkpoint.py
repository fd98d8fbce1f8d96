"""NLE checkpoints: ``nle.pt`` (float16 weights, source vocabulary, word counts) and ``config.json``
(the training config, provenance, history and metrics), and the source :class:`Vocab` they carry."""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from kitti_lang.errors import ModelError
from kitti_lang.language.model import UNK, NLEModelConfig, Seq2Seq
from kitti_lang.language.text import COMMON_WORDS, SpellFixer, canonicalise, count_words, normalise, normalise_split, split_words
from kitti_lang.language.text import UNK as UNK_WORD

CHECKPOINT_NAME = "nle.pt"
CONFIG_NAME = "config.json"


@dataclass
class Vocab:
    """Source words: ``itos`` (ids), ``counts`` (training counts of the raw words, for spelling repair),
    ``canonical`` (junction / signal noun phrases merged, see :func:`~kitti_lang.language.text.canonicalise`)."""

    itos: list[str]
    counts: dict[str, int]
    canonical: bool = False

    def __post_init__(self):
        self.stoi = {w: i for i, w in enumerate(self.itos)}
        self.fixer = SpellFixer(self.counts, min_count=5, known=COMMON_WORDS)

    def words(self, text: str) -> list[str]:
        ws = normalise(text, self.fixer)
        return canonicalise(ws) if self.canonical else ws

    def words_of_split(self, split: list[str]) -> list[str]:
        """:meth:`words` of a text whose :func:`~kitti_lang.language.text.split_words` is ``split``."""
        ws = normalise_split(split, self.fixer)
        return canonicalise(ws) if self.canonical else ws

    def ids(self, words: Sequence[str]) -> list[int]:
        return [self.stoi.get(w, UNK) for w in words]

    @classmethod
    def build(cls, texts: Sequence[str], min_count: int, canonical: bool = False) -> "Vocab":
        """Words seen ``min_count`` times, minus rare misspellings of frequent words ("scond" seen twice
        next to "second" seen 3000 times): those are left to the spelling repair instead."""
        counts = count_words(split_words(t) for t in texts)
        frequent = SpellFixer({w: c for w, c in counts.items() if c >= 50}, min_count=50)
        raw: dict[str, int] = {}
        for w, c in counts.items():
            if c < min_count:
                continue
            if c < 20 and w not in COMMON_WORDS:
                fix = frequent.fix(w)
                if fix is not None and fix != w and counts.get(fix, 0) >= 20 * c:
                    continue
            raw[w] = c
        probe = cls(["<pad>", UNK_WORD] + sorted(raw), raw, canonical)
        final = count_words(probe.words(t) for t in texts)
        keep = sorted((w for w, c in final.items() if c >= min_count and w != UNK_WORD), key=lambda w: (-final[w], w))
        return cls(["<pad>", UNK_WORD] + keep, raw, canonical)


def save_checkpoint(model: Seq2Seq, vocab: Vocab, model_config: NLEModelConfig, summary: dict, out_dir) -> Path:
    """Write ``nle.pt`` (atomically) and ``config.json`` into ``out_dir``."""
    import torch

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    state = {k: (v.half() if v.is_floating_point() else v) for k, v in model.state_dict().items()}
    blob = {"format": 1, "model": model_config.model_dump(mode="json"), "state_dict": state,
            "src_itos": vocab.itos, "word_counts": vocab.counts, "canonical_nouns": vocab.canonical}
    tmp = out / (CHECKPOINT_NAME + ".tmp")
    torch.save(blob, tmp)
    tmp.replace(out / CHECKPOINT_NAME)
    (out / CONFIG_NAME).write_text(json.dumps(summary, indent=2) + "\n")
    return out / CHECKPOINT_NAME


def load_checkpoint(path: str | Path) -> tuple[Seq2Seq, Vocab, dict]:
    """Load ``nle.pt`` (or the folder holding it) -> (model in eval mode, vocab, config.json contents)."""
    import torch

    p = Path(path)
    ckpt = p / CHECKPOINT_NAME if p.is_dir() else p
    if not ckpt.is_file():
        raise ModelError(f"{ckpt}: NLE checkpoint not found; train one with `kitti-lang train nle --out {p}`")
    try:
        blob = torch.load(ckpt, map_location="cpu", weights_only=True)
        cfg = NLEModelConfig(**blob["model"])
        vocab = Vocab(list(blob["src_itos"]), dict(blob["word_counts"]), bool(blob.get("canonical_nouns", False)))
        model = Seq2Seq(cfg, len(vocab.itos))
        model.load_state_dict({k: v.float() if v.is_floating_point() else v for k, v in blob["state_dict"].items()})
    except ModelError:
        raise
    except Exception as e:  # noqa: BLE001 - any unreadable/mismatching file is the same user problem
        raise ModelError(f"{ckpt}: not a usable NLE checkpoint ({type(e).__name__}: {e}); retrain with "
                         f"`kitti-lang train nle --out {ckpt.parent}`") from None
    model.eval()
    cfg_json = ckpt.parent / CONFIG_NAME
    meta = json.loads(cfg_json.read_text()) if cfg_json.is_file() else {}
    return model, vocab, meta


def record_metrics(checkpoint: str | Path, metrics: dict) -> Path:
    """Store an evaluation result under "metrics" in the checkpoint's config.json."""
    p = Path(checkpoint)
    cfg_json = (p if p.is_dir() else p.parent) / CONFIG_NAME
    meta = json.loads(cfg_json.read_text()) if cfg_json.is_file() else {}
    meta["metrics"] = metrics
    from kitti_lang.safeio import atomic_write_text

    return atomic_write_text(cfg_json, json.dumps(meta, indent=2) + "\n")  # no stray config.json.tmp on failure
