"""Training of the NLE model (imports torch through :mod:`kitti_lang.language.model`).

``train(config, out_dir)`` generates the corpus from the config's seed, builds the vocabulary, trains
with teacher forcing (Adam, gradient clipping, word dropout to ``<unk>``; with ``fresh_data`` every
epoch after the first sees newly generated instructions of the training templates and constructions,
see :func:`~kitti_lang.language.corpus.fresh_training_examples`), keeps the epoch with the best
validation exact match (or the average of the low-learning-rate epochs when that is better), and
writes the checkpoint (:mod:`kitti_lang.language.checkpoint`) with this config, provenance, training
time and history.
"""

from __future__ import annotations

import math
import platform
import random
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import torch
from torch import nn

from kitti_lang.language.checkpoint import Vocab, save_checkpoint
from kitti_lang.language.corpus import Corpus, Example, fresh_training_examples, generate
from kitti_lang.language.decode import collate
from kitti_lang.language.evaluate import evaluate_model
from kitti_lang.language.model import EOS, TGT_ITOS, TGT_PAD, UNK, Seq2Seq, count_parameters
from kitti_lang.language.settings import NLETrainConfig

# words never dropped to <unk> in training: dropping them would make the target unknowable
KEYWORDS = frozenset(
    "left right lefts rights first second third fourth fifth sixth next one two three four five six couple "
    "light lights signal signals traffic stoplight stoplights stop junction junctions intersection "
    "intersections crossroad crossroads crossing crossings corner corners straight skip ignore pass miss avoid "
    "leave past don't not but after again until till end through across cross number count last turn turns "
    "take make at red set sets twice times without each row again another".split())


def decay_start(config: NLETrainConfig, epoch: int, elapsed_s: float, epoch_s: float,
                budget_s: float | None = None) -> bool:
    """Whether the learning-rate decay starts at ``epoch`` (1-based), ``elapsed_s`` after the start of
    training, when the last epoch took ``epoch_s`` (``budget_s``: the time allowed, by default
    ``max_minutes``). It starts at ``config.lr_decay_start``, or earlier when, at that pace, the planned
    decay epochs (``lr_decay_start`` .. ``epochs``) would no longer fit in the budget: on a slow (shared)
    machine the run then still ends with low-learning-rate epochs instead of being cut by the time guard
    at a high learning rate."""
    if epoch >= config.lr_decay_start:
        return True
    if epoch <= 2 or epoch_s <= 0:  # the first epoch's pace includes warm-up
        return False
    budget = 60 * config.max_minutes if budget_s is None else budget_s
    n_decay = config.epochs - config.lr_decay_start + 1
    return elapsed_s + n_decay * epoch_s > budget


class _Clock:
    """The two time guards: CPU time of this process (``max_minutes``) and wall time (``max_wall_minutes``)."""

    def __init__(self, config: NLETrainConfig):
        self.config = config
        self.wall0, self.cpu0 = time.perf_counter(), time.process_time()
        self.epoch_wall = self.epoch_cpu = 0.0
        self._e_wall = self._e_cpu = 0.0

    def elapsed(self) -> tuple[float, float]:
        return time.perf_counter() - self.wall0, time.process_time() - self.cpu0

    def epoch_started(self) -> None:
        self._e_wall, self._e_cpu = time.perf_counter(), time.process_time()

    def epoch_ended(self) -> None:
        self.epoch_wall, self.epoch_cpu = time.perf_counter() - self._e_wall, time.process_time() - self._e_cpu

    def guards(self):
        """(elapsed, last epoch's duration, budget) per guard, in seconds."""
        wall, cpu = self.elapsed()
        out = [(cpu, self.epoch_cpu, 60 * self.config.max_minutes)]
        if self.config.max_wall_minutes is not None:
            out.append((wall, self.epoch_wall, 60 * self.config.max_wall_minutes))
        return out

    def next_epoch_fits(self) -> bool:
        return all(el + ep <= budget for el, ep, budget in self.guards())

    def decay_now(self, epoch: int) -> bool:
        return any(decay_start(self.config, epoch, el, ep, budget) for el, ep, budget in self.guards())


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


@dataclass
class _Run:
    """The state of one training run."""

    config: NLETrainConfig
    corpus: Corpus
    vocab: Vocab
    model: Seq2Seq
    opt: torch.optim.Optimizer
    rng: random.Random
    t0: float
    step: int = 0
    history: list = field(default_factory=list)
    best: tuple = (-1.0, None, 0)  # (val exact match, state dict, epoch)
    tail: list = field(default_factory=list)  # weights of the epochs with a decaying learning rate
    decay_from: int | None = None  # the first epoch with a decaying learning rate
    last: int = 0  # the last epoch trained
    stopped: str = "epochs"

    def items(self, examples: Sequence[Example]):
        """(source ids, target ids) per example, and which source words are keywords."""
        words = [self.vocab.words(e.text) for e in examples]
        its = [(self.vocab.ids(w), _tgt_ids(e.tokens)) for w, e in zip(words, examples)]
        return its, {id(it): [x in KEYWORDS for x in w] for it, w in zip(its, words)}

    def epoch_items(self, epoch: int):
        cfg, corpus = self.config, self.corpus
        if cfg.fresh_data and epoch > 1:
            fresh = fresh_training_examples(corpus, len(corpus["train"]), epoch - 1, cfg.fresh_long_share,
                                            cfg.fresh_long_plan_share, cfg.fresh_clause_share)
            return self.items(fresh + corpus["null_train"])
        return self.items(corpus["train"] + corpus["null_train"])


def _train_epoch(run: _Run, epoch: int, items, kw_by_item, loss_fn, progress, steps_total: int) -> float:
    """One pass over ``items``; returns the mean training loss per target token."""
    cfg, model, rng = run.config, run.model, run.rng
    model.train()
    tot_loss, tot_tok = 0.0, 0
    for batch in _batches(items, cfg.batch_size, rng):
        if cfg.word_dropout > 0:
            batch = [([UNK if (not kw_by_item[id(it)][j] and rng.random() < cfg.word_dropout) else w
                       for j, w in enumerate(it[0])], it[1]) for it in batch]
        src, lengths, tin, tout = collate(batch)
        logits = model(src, lengths, tin)
        ntok = int((tout != TGT_PAD).sum())
        loss = loss_fn(logits.reshape(-1, logits.shape[-1]), tout.reshape(-1))
        run.opt.zero_grad()
        (loss / ntok).backward()
        nn.utils.clip_grad_norm_(model.parameters(), cfg.clip)
        run.opt.step()
        run.step += 1
        tot_loss += float(loss.detach())
        tot_tok += ntok
        if progress:
            progress({"phase": "train", "epoch": epoch, "step": run.step, "steps": steps_total,
                      "loss": tot_loss / max(tot_tok, 1), "elapsed_s": time.perf_counter() - run.t0})
        if cfg.max_steps is not None and run.step >= cfg.max_steps:
            break
    return tot_loss / max(tot_tok, 1)


def _set_learning_rate(run: _Run, epoch: int, clock: _Clock) -> None:
    cfg = run.config
    if run.decay_from is None and clock.decay_now(epoch):
        run.decay_from = epoch
    if run.decay_from is not None:
        for g in run.opt.param_groups:
            g["lr"] = cfg.lr * 0.5 ** (epoch - run.decay_from + 1)


def _after_epoch(run: _Run, epoch: int, loss: float, progress, steps_total: int) -> None:
    """Validate, remember the best weights and the decaying epochs' weights."""
    val = _validate(run, run.corpus["val"][:2500])
    run.history.append({"epoch": epoch, "train_loss": loss, "val_exact_match": val["exact_match"],
                        "elapsed_s": round(time.perf_counter() - run.t0, 1), "cpu_s": round(time.process_time(), 1)})
    if progress:
        progress({"phase": "val", "epoch": epoch, "step": run.step, "steps": steps_total, "loss": loss,
                  "val_exact_match": val["exact_match"], "elapsed_s": time.perf_counter() - run.t0})
    state = {k: v.detach().clone() for k, v in run.model.state_dict().items()}
    if val["exact_match"] > run.best[0]:
        run.best = (val["exact_match"], state, epoch)
    if run.decay_from is not None:
        run.tail.append(state)


def _validate(run: _Run, examples: Sequence[Example]) -> dict:
    """Validation exact match: the bare model reading each instruction whole, or (``val_clauses``) the
    encoder as it is used, clause by clause with its refusal checks."""
    if not run.config.val_clauses:
        return evaluate_model(run.model, run.vocab, examples)
    from kitti_lang.language.encode import NaturalLanguageEncoder
    from kitti_lang.language.evaluate import score

    run.model.eval()
    nle = NaturalLanguageEncoder(run.model, run.vocab)
    return score([e.tokens for e in examples], [r.encoding for r in nle.encode_many([e.text for e in examples])])


def _choose_weights(run: _Run) -> str:
    """Load the best epoch's weights, or the average of the decaying epochs when that validates better."""
    chosen = f"epoch {run.best[2]}"
    tail = run.tail
    if len(tail) >= 2:  # the average of the low-learning-rate epochs is often better than any one of them
        avg = {k: (torch.stack([t[k].float() for t in tail]).mean(0).to(tail[0][k].dtype)
                   if tail[0][k].is_floating_point() else tail[-1][k]) for k in tail[0]}
        run.model.load_state_dict(avg)
        val_avg = _validate(run, run.corpus["val"])["exact_match"]
        run.history.append({"epoch": f"average of last {len(tail)}", "val_exact_match": val_avg})
        if val_avg >= run.best[0]:
            run.best = (val_avg, avg, run.best[2])
            chosen = f"average of epochs {run.last - len(tail) + 1}-{run.last}"
    run.model.load_state_dict(run.best[1])
    return chosen


def train(config: NLETrainConfig, out_dir: str | Path | None = None,
          progress: Callable[[dict], None] | None = None, corpus: Corpus | None = None,
          command: str | None = None) -> dict:
    """Train and (if ``out_dir``) save. ``progress`` receives dicts: {"phase", "epoch", "step", "steps",
    "loss", "val_exact_match", "elapsed_s"}. ``command``: how the run was started, for the provenance.
    Returns the summary written to config.json."""
    from kitti_lang.provenance import git_commit

    commit = git_commit()  # the code this run imports: the checkout may move on while it trains
    clock = _Clock(config)
    t0 = clock.wall0
    torch.set_num_threads(config.threads)
    torch.manual_seed(config.seed)
    corpus = corpus or generate(config.corpus)
    vocab = Vocab.build([e.text for e in corpus["train"] + corpus["null_train"]], config.min_word_count,
                        config.canonical_nouns)
    model = Seq2Seq(config.model, len(vocab.itos))
    run = _Run(config, corpus, vocab, model, torch.optim.Adam(model.parameters(), lr=config.lr),
               random.Random(config.seed), t0)
    loss_fn = nn.CrossEntropyLoss(ignore_index=TGT_PAD, reduction="sum", label_smoothing=config.label_smoothing)
    steps_total = math.ceil((len(corpus["train"]) + len(corpus["null_train"])) / config.batch_size) * config.epochs
    for epoch in range(1, config.epochs + 1):
        if epoch > 1 and not clock.next_epoch_fits():
            run.stopped = "max_minutes"
            break
        clock.epoch_started()
        items, kw_by_item = run.epoch_items(epoch)
        _set_learning_rate(run, epoch, clock)
        run.last = epoch
        loss = _train_epoch(run, epoch, items, kw_by_item, loss_fn, progress, steps_total)
        _after_epoch(run, epoch, loss, progress, steps_total)
        if config.max_steps is not None and run.step >= config.max_steps:
            run.stopped = "max_steps"
            break
        clock.epoch_ended()
    chosen = _choose_weights(run)
    summary = _summary(run, chosen, *clock.elapsed(), command, commit)
    summary["corpus_fingerprint"] = corpus.fingerprint()  # the evaluation checks its regenerated corpus against it
    if out_dir is not None:
        save_checkpoint(model, vocab, config.model, summary, out_dir)
    return summary


def _summary(run: _Run, chosen: str, wall_s: float, cpu_s: float, command: str | None, commit: str | None) -> dict:
    from kitti_lang.provenance import versions

    return {
        "config": run.config.model_dump(mode="json"),
        "provenance": {"command": command, "git_commit": commit, **versions(),
                       "platform": platform.platform(), "created": time.strftime("%Y-%m-%dT%H:%M:%S%z")},
        "vocab_size": len(run.vocab.itos),
        "parameters": count_parameters(run.model),
        "best_epoch": run.best[2],
        "chosen_weights": chosen,
        "val_exact_match": run.best[0],
        "stopped": run.stopped,
        "lr_decay_from_epoch": run.decay_from,
        "train_seconds": round(wall_s, 1),
        "train_cpu_seconds": round(cpu_s, 1),
        "threads": run.config.threads,
        "history": run.history,
    }
