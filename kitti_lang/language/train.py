"""Training and evaluation of the NLE model (imports torch through :mod:`kitti_lang.language.model`).

``train(config, out_dir)`` generates the corpus from the config's seed, builds the vocabulary, trains
with teacher forcing (Adam, gradient clipping, word dropout to ``<unk>``; with ``fresh_data`` every
epoch after the first sees newly generated instructions of the training templates, see
:func:`~kitti_lang.language.corpus.fresh_training_examples`), keeps the epoch with the best validation
exact match (or the average of the low-learning-rate epochs when that is better), and writes ``out_dir/nle.pt`` (weights in float16, vocabulary) and
``out_dir/config.json`` (this config, provenance, training time and per-split metrics).

Metrics: *exact match* = the whole predicted encoding equals the gold one; *token accuracy* = matching
positions / max(len(gold), len(predicted)), summed over the split. An instruction the encoder rejects
(no behaviour found) counts as an empty prediction.
"""

from __future__ import annotations

import json
import math
import platform
import random
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import torch
from pydantic import BaseModel, ConfigDict, Field
from torch import nn

from kitti_lang.errors import ModelError
from kitti_lang.language.corpus import Corpus, CorpusConfig, Example, fresh_training_examples, generate
from kitti_lang.language.model import BOS, EOS, PAD, TGT_ITOS, TGT_PAD, UNK, NLEModelConfig, Seq2Seq, count_parameters
from kitti_lang.language.text import (COMMON_WORDS, UNK as UNK_WORD, SpellFixer, canonicalise, count_words, normalise,
                                     split_words)

CHECKPOINT_NAME = "nle.pt"
CONFIG_NAME = "config.json"
MAX_SRC_WORDS = 80
# words never dropped to <unk> in training: dropping them would make the target unknowable
KEYWORDS = frozenset(
    "left right lefts rights first second third fourth fifth sixth next one two three four five six couple "
    "light lights signal signals traffic stoplight stoplights stop junction junctions intersection "
    "intersections crossroad crossroads crossing crossings corner corners straight skip ignore pass miss avoid "
    "leave past don't not but after again until till end through across cross number count last turn turns "
    "take make at red set sets".split())


class NLETrainConfig(BaseModel):
    """Everything ``kitti-lang train nle`` depends on; dumped next to the checkpoint."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    seed: int = 0
    corpus: CorpusConfig = CorpusConfig()
    model: NLEModelConfig = NLEModelConfig()
    epochs: int = Field(18, ge=1)
    batch_size: int = Field(64, ge=1)
    lr: float = Field(2e-3, gt=0)
    lr_decay_start: int = Field(13, ge=1, description="halve the learning rate every epoch from this one on "
                                "(earlier on a slow machine, see decay_start)")
    clip: float = Field(5.0, gt=0)
    fresh_data: bool = Field(True, description="from epoch 2 on, train each epoch on n_train new generated "
                             "instructions (training templates only, none equal to a val/test/held-out text)")
    fresh_long_share: float = Field(0.3, ge=0, le=1, description="share of the fresh instructions drawn with "
                                    "3-5 decisions more often (corpus.LONG_PLAN_STEPS_WEIGHTS)")
    label_smoothing: float = Field(0.0, ge=0, lt=1)
    word_dropout: float = Field(0.1, ge=0, lt=1, description="chance a non-keyword source word becomes <unk>")
    min_word_count: int = Field(2, ge=1)
    canonical_nouns: bool = Field(True, description="merge junction / signal noun phrases before the model")
    threads: int = Field(1, ge=1, description="torch CPU threads; 1 is fastest on a shared machine")
    max_minutes: float = Field(14.0, gt=0, description="no new epoch is started when, at the pace of the last "
                               "one, it would end after this wall time (minutes since the start)")
    max_steps: int | None = Field(None, ge=1, description="stop after this many updates (smoke tests)")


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
        return (canonicalise(ws) if self.canonical else ws)[:MAX_SRC_WORDS]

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


def decay_start(config: NLETrainConfig, epoch: int, elapsed_s: float, epoch_s: float) -> bool:
    """Whether the learning-rate decay starts at ``epoch`` (1-based), ``elapsed_s`` after the start of
    training, when the last epoch took ``epoch_s``. It starts at ``config.lr_decay_start``, or earlier
    when, at that pace, the planned decay epochs (``lr_decay_start`` .. ``epochs``) would no longer fit
    in ``max_minutes``: on a slow (shared) machine the run then still ends with low-learning-rate epochs
    instead of being cut by the time guard at a high learning rate."""
    if epoch >= config.lr_decay_start:
        return True
    if epoch <= 2 or epoch_s <= 0:  # the first epoch's pace includes warm-up
        return False
    n_decay = config.epochs - config.lr_decay_start + 1
    return elapsed_s + n_decay * epoch_s > 60 * config.max_minutes


def _tgt_ids(tokens: Sequence[str]) -> list[int]:
    return [TGT_ITOS.index(t) for t in tokens] + [EOS]


def _batches(items: list[tuple[list[int], list[int]]], batch_size: int, rng: random.Random | None):
    """Length-bucketed batches; shuffled when rng is given."""
    order = list(range(len(items)))
    if rng is not None:
        rng.shuffle(order)
    # sort inside chunks of 50 batches so a batch has similar lengths
    chunk = batch_size * 50
    batches = []
    for s in range(0, len(order), chunk):
        # the decoder loop costs B x max target length, the packed encoder only real words: sort by target
        part = sorted(order[s : s + chunk], key=lambda i: (len(items[i][1]), len(items[i][0])))
        batches += [part[j : j + batch_size] for j in range(0, len(part), batch_size)]
    if rng is not None:
        rng.shuffle(batches)
    for b in batches:
        yield [items[i] for i in b]


def _collate(batch):
    S = max(1, max(len(s) for s, _ in batch))
    T = max(len(t) for _, t in batch)
    src = torch.full((len(batch), S), PAD, dtype=torch.long)
    lengths = torch.tensor([max(1, len(s)) for s, _ in batch], dtype=torch.long)
    tin = torch.full((len(batch), T), TGT_PAD, dtype=torch.long)
    tout = torch.full((len(batch), T), TGT_PAD, dtype=torch.long)
    for i, (s, t) in enumerate(batch):
        if s:
            src[i, : len(s)] = torch.tensor(s)
        else:
            src[i, 0] = UNK
        tin[i, 0] = BOS
        tin[i, 1 : len(t)] = torch.tensor(t[:-1])
        tout[i, : len(t)] = torch.tensor(t)
    return src, lengths, tin, tout


# ------------------------------------------------------------------------------------------ metrics

def score(gold: Sequence[Sequence[str]], pred: Sequence[Sequence[str] | None]) -> dict[str, float]:
    """Exact match and token accuracy (see module docstring); ``None`` predictions count as empty."""
    em = 0
    hit = 0
    tot = 0
    for g, p in zip(gold, pred):
        p = tuple(p or ())
        g = tuple(g)
        em += p == g
        hit += sum(a == b for a, b in zip(g, p))
        tot += max(len(g), len(p), 1)
    n = max(len(gold), 1)
    return {"exact_match": em / n, "token_accuracy": hit / max(tot, 1), "n": len(gold)}


# ------------------------------------------------------------------------------------------ training

def train(config: NLETrainConfig, out_dir: str | Path | None = None,
          progress: Callable[[dict], None] | None = None, corpus: Corpus | None = None) -> dict:
    """Train and (if ``out_dir``) save. ``progress`` receives dicts: {"phase", "epoch", "step", "steps",
    "loss", "val_exact_match", "elapsed_s"}. Returns the summary written to config.json."""
    t0, c0 = time.perf_counter(), time.process_time()
    torch.set_num_threads(config.threads)
    torch.manual_seed(config.seed)
    rng = random.Random(config.seed)
    corpus = corpus or generate(config.corpus.model_copy(update={"seed": config.corpus.seed}))
    train_ex = corpus["train"] + corpus["null_train"]
    vocab = Vocab.build([e.text for e in train_ex], config.min_word_count, config.canonical_nouns)
    model = Seq2Seq(config.model, len(vocab.itos))
    opt = torch.optim.Adam(model.parameters(), lr=config.lr)
    loss_fn = nn.CrossEntropyLoss(ignore_index=TGT_PAD, reduction="sum", label_smoothing=config.label_smoothing)

    def encode_items(examples: Sequence[Example]):
        words = [vocab.words(e.text) for e in examples]
        its = [(vocab.ids(w), _tgt_ids(e.tokens)) for w, e in zip(words, examples)]
        return its, {id(it): [x in KEYWORDS for x in w] for it, w in zip(its, words)}

    items, kw_by_item = encode_items(train_ex)
    steps_per_epoch = math.ceil(len(items) / config.batch_size)
    best = (-1.0, None, 0)
    step = 0
    history = []
    stopped = "epochs"
    tail: list[dict] = []  # weights of the epochs with a decaying learning rate, for averaging
    epoch_s = 0.0
    last = 0  # the last epoch trained
    decay_from: int | None = None  # the first epoch with a decaying learning rate
    for epoch in range(1, config.epochs + 1):
        e0 = time.perf_counter()
        if epoch > 1 and (e0 - t0 + epoch_s) / 60 > config.max_minutes:
            stopped = "max_minutes"
            break
        if config.fresh_data and epoch > 1:
            items, kw_by_item = encode_items(fresh_training_examples(corpus, len(corpus["train"]), epoch - 1,
                                                                     config.fresh_long_share)
                                             + corpus["null_train"])
        if decay_from is None and decay_start(config, epoch, e0 - t0, epoch_s):
            decay_from = epoch
        if decay_from is not None:
            for g in opt.param_groups:
                g["lr"] = config.lr * 0.5 ** (epoch - decay_from + 1)
        model.train()
        last = epoch
        tot_loss, tot_tok = 0.0, 0
        for batch in _batches(items, config.batch_size, rng):
            if config.word_dropout > 0:
                batch = [([UNK if (not kw_by_item[id(it)][j] and rng.random() < config.word_dropout) else w
                           for j, w in enumerate(it[0])], it[1]) for it in batch]
            src, lengths, tin, tout = _collate(batch)
            logits = model(src, lengths, tin)
            ntok = int((tout != TGT_PAD).sum())
            loss = loss_fn(logits.reshape(-1, logits.shape[-1]), tout.reshape(-1))
            opt.zero_grad()
            (loss / ntok).backward()
            nn.utils.clip_grad_norm_(model.parameters(), config.clip)
            opt.step()
            step += 1
            tot_loss += float(loss.detach())
            tot_tok += ntok
            if progress:
                progress({"phase": "train", "epoch": epoch, "step": step, "steps": steps_per_epoch * config.epochs,
                          "loss": tot_loss / max(tot_tok, 1), "elapsed_s": time.perf_counter() - t0})
            if config.max_steps is not None and step >= config.max_steps:
                break
        val = evaluate_model(model, vocab, corpus["val"][: 2500])
        history.append({"epoch": epoch, "train_loss": tot_loss / max(tot_tok, 1), "val_exact_match": val["exact_match"],
                        "elapsed_s": round(time.perf_counter() - t0, 1)})
        if progress:
            progress({"phase": "val", "epoch": epoch, "step": step, "steps": steps_per_epoch * config.epochs,
                      "loss": tot_loss / max(tot_tok, 1), "val_exact_match": val["exact_match"],
                      "elapsed_s": time.perf_counter() - t0})
        if val["exact_match"] > best[0]:
            best = (val["exact_match"], {k: v.detach().clone() for k, v in model.state_dict().items()}, epoch)
        if decay_from is not None:
            tail.append({k: v.detach().clone() for k, v in model.state_dict().items()})
        if config.max_steps is not None and step >= config.max_steps:
            stopped = "max_steps"
            break
        epoch_s = time.perf_counter() - e0
    chosen = f"epoch {best[2]}"
    if len(tail) >= 2:  # the average of the low-learning-rate epochs is often better than any one of them
        avg = {k: (torch.stack([t[k].float() for t in tail]).mean(0).to(tail[0][k].dtype)
                   if tail[0][k].is_floating_point() else tail[-1][k]) for k in tail[0]}
        model.load_state_dict(avg)
        val_avg = evaluate_model(model, vocab, corpus["val"])["exact_match"]
        history.append({"epoch": f"average of last {len(tail)}", "val_exact_match": val_avg})
        if val_avg >= best[0]:
            best = (val_avg, avg, best[2])
            chosen = f"average of epochs {last - len(tail) + 1}-{last}"
    model.load_state_dict(best[1])
    train_s = time.perf_counter() - t0
    summary = {
        "config": config.model_dump(mode="json"),
        "provenance": provenance(),
        "vocab_size": len(vocab.itos),
        "parameters": count_parameters(model),
        "best_epoch": best[2],
        "chosen_weights": chosen,
        "val_exact_match": best[0],
        "stopped": stopped,
        "lr_decay_from_epoch": decay_from,
        "train_seconds": round(train_s, 1),
        "train_cpu_seconds": round(time.process_time() - c0, 1),
        "threads": config.threads,
        "history": history,
    }
    if out_dir is not None:
        save_checkpoint(model, vocab, config, summary, out_dir)
    return summary


def provenance() -> dict:
    import pydantic

    import kitti_lang

    prog = Path(sys.argv[0])
    via_cli = prog.name == "kitti-lang" or (prog.name == "__main__.py" and prog.parent.name == "kitti_lang")
    command = " ".join(["kitti-lang"] + sys.argv[1:]) if via_cli else " ".join(sys.argv)
    return {"command": command, "python": platform.python_version(), "torch": torch.__version__,
            "pydantic": pydantic.__version__, "kitti_lang": kitti_lang.__version__,
            "platform": platform.platform(), "created": time.strftime("%Y-%m-%dT%H:%M:%S%z")}


# ------------------------------------------------------------------------------------------ checkpoint

def save_checkpoint(model: Seq2Seq, vocab: Vocab, config: NLETrainConfig, summary: dict, out_dir) -> Path:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    state = {k: (v.half() if v.is_floating_point() else v) for k, v in model.state_dict().items()}
    blob = {"format": 1, "model": config.model.model_dump(mode="json"), "state_dict": state,
            "src_itos": vocab.itos, "word_counts": vocab.counts, "canonical_nouns": vocab.canonical}
    tmp = out / (CHECKPOINT_NAME + ".tmp")
    torch.save(blob, tmp)
    tmp.replace(out / CHECKPOINT_NAME)
    (out / CONFIG_NAME).write_text(json.dumps(summary, indent=2) + "\n")
    return out / CHECKPOINT_NAME


def load_checkpoint(path: str | Path) -> tuple[Seq2Seq, Vocab, dict]:
    """Load ``nle.pt`` (or the folder holding it) -> (model in eval mode, vocab, config.json contents)."""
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


# ------------------------------------------------------------------------------------------ evaluation

def decode_texts(model: Seq2Seq, vocab: Vocab, texts: Sequence[str], beam: int = 1, batch_size: int = 128):
    """Raw model output for each text: list of (tokens, Decoded)."""
    words = [vocab.words(t) for t in texts]
    order = sorted(range(len(texts)), key=lambda i: len(words[i]))
    out: list = [None] * len(texts)
    model.eval()
    for s in range(0, len(order), batch_size):
        idx = order[s : s + batch_size]
        batch = [(vocab.ids(words[i]), [EOS]) for i in idx]
        src, lengths, _, _ = _collate(batch)
        decs = model.greedy(src, lengths) if beam <= 1 else model.beam(src, lengths, beam)
        for i, d in zip(idx, decs):
            out[i] = (tuple(TGT_ITOS[j] for j in d.ids), d)
    return out


def evaluate_model(model: Seq2Seq, vocab: Vocab, examples: Sequence[Example], beam: int = 1) -> dict:
    dec = decode_texts(model, vocab, [e.text for e in examples], beam)
    return score([e.tokens for e in examples], [d[0] for d in dec])


def check_config_file(path: str | Path) -> NLETrainConfig:
    """Read a training config (YAML or JSON) -> NLETrainConfig; errors name the file."""
    from kitti_lang.config import read_yaml, validate

    p = Path(path)

    raw = read_yaml(p)
    if isinstance(raw, dict) and "config" in raw and "provenance" in raw:
        raw = raw["config"]  # a config.json written next to a checkpoint
    return validate(NLETrainConfig, raw or {}, p)


def evaluate_all(checkpoint: str | Path, beam: int = 1, threads: int = 1) -> dict:
    """Model (through :class:`~kitti_lang.language.encode.NaturalLanguageEncoder`, i.e. with the
    no-behaviour check) and rule parser on: the test split, the held-out template split, the generated
    no-behaviour split, and the hand-written sets of :mod:`kitti_lang.language.people`. The corpus is
    regenerated from the checkpoint's recorded config (same seed -> same splits)."""
    from kitti_lang.language.encode import NaturalLanguageEncoder
    from kitti_lang.language.people import NO_BEHAVIOUR, PEOPLE_DEV

    torch.set_num_threads(threads)
    model_enc = NaturalLanguageEncoder.load(checkpoint, beam=beam, threads=threads)
    rules_enc = NaturalLanguageEncoder.load(engine="rules")
    meta = model_enc.meta
    if "config" not in meta:
        raise ModelError(f"{checkpoint}: config.json with the training config is missing; cannot regenerate the corpus")
    cfg = NLETrainConfig(**meta["config"])
    corpus = generate(cfg.corpus)
    sets: dict[str, list[tuple[str, tuple[str, ...]]]] = {
        "test": [(e.text, e.tokens) for e in corpus["test"]],
        "heldout_templates": [(e.text, e.tokens) for e in corpus["heldout"]],
        "no_behaviour": [(e.text, ()) for e in corpus["null_eval"]],
        "handwritten": [(t, tuple(g.split())) for t, g in PEOPLE_DEV],
        "handwritten_no_behaviour": [(t, ()) for t in NO_BEHAVIOUR],
    }
    out: dict = {"checkpoint": str(checkpoint), "beam": beam, "threads": threads, "splits": {},
                 "corpus_seed": cfg.corpus.seed, "provenance": provenance()}
    timing = 0.0
    for name, pairs in sets.items():
        texts = [t for t, _ in pairs]
        gold = [g for _, g in pairs]
        t0 = time.perf_counter()
        pm = model_enc.encode_many(texts)
        dt = time.perf_counter() - t0
        if name == "test":
            timing = 1000 * dt / max(len(texts), 1)
        pr = rules_enc.encode_many(texts)
        out["splits"][name] = {"model": score(gold, [r.encoding for r in pm]),
                               "rules": score(gold, [r.encoding for r in pr])}
    out["ms_per_instruction"] = timing
    return out


def record_metrics(checkpoint: str | Path, metrics: dict) -> Path:
    """Store an :func:`evaluate_all` result under "metrics" in the checkpoint's config.json."""
    p = Path(checkpoint)
    cfg_json = (p if p.is_dir() else p.parent) / CONFIG_NAME
    meta = json.loads(cfg_json.read_text()) if cfg_json.is_file() else {}
    meta["metrics"] = metrics
    from kitti_lang.safeio import atomic_write_text

    return atomic_write_text(cfg_json, json.dumps(meta, indent=2) + "\n")  # no stray config.json.tmp on failure
