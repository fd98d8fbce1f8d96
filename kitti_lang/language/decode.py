"""Batched decoding with the torch model: padding a batch (also used by training) and greedy / beam
decoding of many instructions. One instruction at a time goes through :class:`~kitti_lang.language.model.GreedyOne`."""

from __future__ import annotations

from collections.abc import Sequence

import torch

from kitti_lang.language.checkpoint import Vocab
from kitti_lang.language.model import BOS, EOS, PAD, TGT_ITOS, TGT_PAD, UNK, Seq2Seq


def collate(batch: Sequence[tuple[list[int], list[int]]]):
    """(source ids, target ids ending in <eos>) pairs -> src (B,S), lengths (B,), tgt_in (B,T), tgt_out (B,T)."""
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


def decode_texts(model: Seq2Seq, vocab: Vocab, texts: Sequence[str], beam: int = 1, batch_size: int = 128):
    """Raw model output for each text (the whole text as one source): list of (tokens, Decoded)."""
    return decode_words(model, vocab, [vocab.words(t) for t in texts], beam, batch_size)


def decode_words(model: Seq2Seq, vocab: Vocab, words: Sequence[Sequence[str]], beam: int = 1, batch_size: int = 128):
    """Raw model output for each normalised word list (:meth:`Vocab.words`): list of (tokens, Decoded)."""
    order = sorted(range(len(words)), key=lambda i: len(words[i]))
    out: list = [None] * len(words)
    model.eval()
    for s in range(0, len(order), batch_size):
        idx = order[s : s + batch_size]
        batch = [(vocab.ids(words[i]), [EOS]) for i in idx]
        src, lengths, _, _ = collate(batch)
        decs = model.greedy(src, lengths) if beam <= 1 else model.beam(src, lengths, beam)
        for i, d in zip(idx, decs):
            out[i] = (tuple(TGT_ITOS[j] for j in d.ids), d)
    return out
