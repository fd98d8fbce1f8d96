"""The NLE seq2seq model (torch): a two-layer LSTM encoder-decoder with Luong local attention.

This is the only module of :mod:`kitti_lang.language` that imports torch.

Architecture (Luong et al. 2015, as used by the paper through OpenNMT):

* encoder: word embedding -> ``num_layers`` LSTM, bidirectional by default (OpenNMT's ``brnn``; the
  directions' states are concatenated); ``bidirectional_encoder=False`` gives OpenNMT's plain ``rnn``;
* decoder: ``num_layers`` LSTM initialised from the encoder's final state, with *input feeding* (the
  previous attentional state is fed with the next input) when ``input_feeding`` (then training steps
  through the target one word at a time; without it the whole target is one LSTM call);
* attention ``local-p``: an aligned source position p_t = S * sigmoid(v_p . tanh(W_p h_t)) is predicted
  for each target step; "general" scores h_t W_a h_s are soft-maxed inside the window [p_t - D, p_t + D]
  and weighted by a Gaussian exp(-(s - p_t)^2 / (2 (D/2)^2)). ``local-m`` uses p_t = t, ``global`` the
  whole source;
* h~_t = tanh(W_c [c_t; h_t]) -> linear -> softmax over the 8 behaviour tokens plus <eos>.

Shapes: B batch, S source length, T target length, E embedding, H hidden, V vocabulary.
"""

from __future__ import annotations

import functools
import math
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Literal, NamedTuple

import numpy as np
import torch
from pydantic import BaseModel, ConfigDict, Field
from torch import Tensor, nn

from kitti_lang.language.tokens import MAX_ENCODING_LEN, TOKENS

PAD, UNK = 0, 1  # source specials
TGT_PAD, BOS, EOS = 0, 1, 2  # target specials
TGT_ITOS: tuple[str, ...] = ("<pad>", "<bos>", "<eos>") + TOKENS
#: decoding steps: one more token than an encoding may have, plus <eos>, so that an over-long plan is
#: seen as one (and refused by the encoder) instead of being cut at the limit
DECODE_STEPS = MAX_ENCODING_LEN + 2


class NLEModelConfig(BaseModel):
    """Model sizes. The paper: embedding 500, hidden 1024, two layers (``NLEModelConfig.paper()``)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    embedding_dim: int = Field(64, ge=8)
    hidden_size: int = Field(96, ge=8)
    num_layers: int = Field(2, ge=1)
    dropout: float = Field(0.2, ge=0, lt=1)
    attention: Literal["local-p", "local-m", "global"] = "local-p"
    window: int = Field(8, ge=1, description="D: half width of the local attention window, in words")
    #: feed the previous attentional state into the next decoder step (Luong's input feeding); off by
    #: default: the decoder is then one LSTM call over the whole target in training, a third faster
    input_feeding: bool = False
    #: OpenNMT's "brnn": each direction has hidden_size / 2 units, concatenated; learns markedly faster here
    bidirectional_encoder: bool = True

    @classmethod
    def paper(cls) -> "NLEModelConfig":
        return cls(embedding_dim=500, hidden_size=1024, num_layers=2, dropout=0.3, bidirectional_encoder=False,
                   input_feeding=True)


@contextmanager
def _native_lstm():
    """oneDNN's LSTM is ~7x slower than the native kernel for one-step calls on small batches (decoding),
    but faster for training; switch it off while decoding."""
    prev = torch.backends.mkldnn.enabled
    torch.backends.mkldnn.enabled = False
    try:
        yield
    finally:
        torch.backends.mkldnn.enabled = prev


@dataclass
class Decoded:
    ids: list[int]  # target ids without <bos>/<eos>
    prob: float  # probability of the whole sequence (incl. <eos>)
    min_token_prob: float


class LocalAttention(nn.Module):
    def __init__(self, hidden: int, mode: str, window: int):
        super().__init__()
        self.mode, self.D = mode, window
        self.W_a = nn.Linear(hidden, hidden, bias=False)
        self.W_p = nn.Linear(hidden, hidden, bias=False)
        self.v_p = nn.Linear(hidden, 1, bias=False)
        self.W_c = nn.Linear(2 * hidden, hidden, bias=False)

    def forward(self, h: Tensor, enc: Tensor, mask: Tensor, src_len: Tensor, t0: int = 0) -> tuple[Tensor, Tensor]:
        """h (B,T,H) decoder states of steps t0..t0+T-1, enc (B,S,H), mask (B,S) True on real words,
        src_len (B,) -> h~ (B,T,H), a (B,T,S)."""
        scores = torch.bmm(self.W_a(h), enc.transpose(1, 2))  # (B,T,S)
        scores = scores.masked_fill(~mask.unsqueeze(1), -1e9)
        if self.mode == "global":
            a = torch.softmax(scores, dim=2)
        else:
            S, T = enc.shape[1], h.shape[1]
            pos = torch.arange(S, device=enc.device, dtype=h.dtype).view(1, 1, S)
            last = (src_len - 1).clamp(min=0).to(h.dtype).view(-1, 1, 1)  # (B,1,1)
            if self.mode == "local-p":
                p = last * torch.sigmoid(self.v_p(torch.tanh(self.W_p(h))))  # (B,T,1)
            else:  # local-m: monotonic, p_t = t
                steps = torch.arange(t0, t0 + T, device=enc.device, dtype=h.dtype).view(1, T, 1)
                p = torch.minimum(steps, last)
            inside = (pos - p).abs() <= self.D
            a = torch.softmax(scores.masked_fill(~inside, -1e9), dim=2)
            sigma = self.D / 2.0
            a = a * torch.exp(-((pos - p) ** 2) / (2 * sigma * sigma))
        ctx = torch.bmm(a, enc)  # (B,T,H)
        return torch.tanh(self.W_c(torch.cat([ctx, h], dim=2))), a


class Seq2Seq(nn.Module):
    def __init__(self, cfg: NLEModelConfig, src_vocab_size: int, tgt_vocab_size: int = len(TGT_ITOS)):
        super().__init__()
        self.cfg = cfg
        E, H, L = cfg.embedding_dim, cfg.hidden_size, cfg.num_layers
        self.src_emb = nn.Embedding(src_vocab_size, E, padding_idx=PAD)
        enc_h = H // 2 if cfg.bidirectional_encoder else H
        self.encoder = nn.LSTM(E, enc_h, num_layers=L, batch_first=True, dropout=cfg.dropout if L > 1 else 0.0,
                               bidirectional=cfg.bidirectional_encoder)
        self.tgt_emb = nn.Embedding(tgt_vocab_size, E, padding_idx=TGT_PAD)
        in0 = E + (H if cfg.input_feeding else 0)
        self.decoder = nn.LSTM(in0, H, num_layers=L, batch_first=True, dropout=cfg.dropout if L > 1 else 0.0)
        self.attn = LocalAttention(H, cfg.attention, cfg.window)
        self.drop = nn.Dropout(cfg.dropout)
        self.out = nn.Linear(H, tgt_vocab_size)

    # ---------------------------------------------------------------- encoder / decoder steps
    def encode(self, src: Tensor, lengths: Tensor):
        """src (B,S) ids, lengths (B,) -> enc (B,S,H), state (h, c) each (L,B,H), mask (B,S)."""
        emb = self.drop(self.src_emb(src))
        if bool((lengths == src.shape[1]).all()):  # no padding (e.g. one instruction): skip packing
            enc, (h, c) = self.encoder(emb)
        else:
            packed = nn.utils.rnn.pack_padded_sequence(emb, lengths.cpu(), batch_first=True, enforce_sorted=False)
            out, (h, c) = self.encoder(packed)
            enc, _ = nn.utils.rnn.pad_packed_sequence(out, batch_first=True, total_length=src.shape[1])
        if self.cfg.bidirectional_encoder:  # (2L,B,H/2) -> (L,B,H)
            h = torch.cat([h[0::2], h[1::2]], dim=2)
            c = torch.cat([c[0::2], c[1::2]], dim=2)
        return enc, (h.contiguous(), c.contiguous()), src != PAD

    def decode(self, y: Tensor, state, feed: Tensor | None, enc: Tensor, mask: Tensor, src_len: Tensor, t0: int):
        """y (B,T) target ids of steps t0.. -> logits (B,T,V), new state, last h~ (B,H).
        With input feeding T must be 1 (h~ of a step is an input of the next)."""
        x = self.tgt_emb(y)
        if self.cfg.input_feeding:
            x = torch.cat([x, feed.unsqueeze(1)], dim=2)
        h, state = self.decoder(x, state)
        h_tilde, _ = self.attn(h, enc, mask, src_len, t0)
        h_tilde = self.drop(h_tilde)
        return self.out(h_tilde), state, h_tilde[:, -1]

    def forward(self, src: Tensor, lengths: Tensor, tgt_in: Tensor) -> Tensor:
        """Teacher forcing: tgt_in (B,T) starting with <bos> -> logits (B,T,V)."""
        enc, state, mask = self.encode(src, lengths)
        if not self.cfg.input_feeding:  # the whole target in one LSTM call
            return self.decode(tgt_in, state, None, enc, mask, lengths, 0)[0]
        B, T = tgt_in.shape
        feed = enc.new_zeros(B, self.cfg.hidden_size)
        logits = []
        for t in range(T):
            lo, state, feed = self.decode(tgt_in[:, t : t + 1], state, feed, enc, mask, lengths, t)
            logits.append(lo)
        return torch.cat(logits, dim=1)

    def step(self, y: Tensor, state, feed: Tensor, enc: Tensor, mask: Tensor, src_len: Tensor, t: int):
        """One decoding step: y (B,) -> logits (B,V), state, feed (B,H)."""
        lo, state, feed = self.decode(y.unsqueeze(1), state, feed, enc, mask, src_len, t)
        return lo[:, 0], state, feed

    # ---------------------------------------------------------------- decoding
    @torch.inference_mode()
    def greedy(self, src: Tensor, lengths: Tensor, max_len: int = DECODE_STEPS) -> list[Decoded]:
        with _native_lstm():
            return self._greedy(src, lengths, max_len)

    def _greedy(self, src: Tensor, lengths: Tensor, max_len: int) -> list[Decoded]:
        enc, state, mask = self.encode(src, lengths)
        B = src.shape[0]
        feed = enc.new_zeros(B, self.cfg.hidden_size)
        y = torch.full((B,), BOS, dtype=torch.long)
        done = torch.zeros(B, dtype=torch.bool)
        ys, lps = [], []
        for t in range(max_len):
            lo, state, feed = self.step(y, state, feed, enc, mask, lengths, t)
            lp = torch.log_softmax(lo, dim=1)
            lp[:, TGT_PAD] = -1e9
            lp[:, BOS] = -1e9
            best, y = lp.max(dim=1)
            ys.append(torch.where(done, torch.full_like(y, TGT_PAD), y))
            lps.append(torch.where(done, torch.zeros_like(best), best))
            done = done | (y == EOS)
            if bool(done.all()):
                break
        Y = torch.stack(ys, 1).tolist()
        LP = torch.stack(lps, 1)
        total = LP.sum(1).exp().tolist()
        minp = LP.exp().masked_fill(torch.stack(ys, 1) == TGT_PAD, 1.0).min(1).values.tolist()
        out = []
        for b in range(B):
            ids = [i for i in Y[b] if i not in (TGT_PAD, EOS)]
            out.append(Decoded(ids, total[b], minp[b]))
        return out

    @torch.inference_mode()
    def beam(self, src: Tensor, lengths: Tensor, beam_size: int = 4, max_len: int = DECODE_STEPS) -> list[Decoded]:
        """Beam search, one instruction at a time (its beams form the batch)."""
        results = []
        with _native_lstm():
            for b in range(src.shape[0]):
                n = int(lengths[b])
                results.append(self._beam_one(src[b : b + 1, :n], lengths[b : b + 1], beam_size, max_len))
        return results

    def _beam_one(self, src: Tensor, lengths: Tensor, K: int, max_len: int) -> Decoded:
        enc, (h0, c0), mask = self.encode(src, lengths)
        hyps: list[tuple[float, list[int], float]] = [(0.0, [], 1.0)]  # (logp, ids, min token prob)
        state = (h0, c0)
        feed = enc.new_zeros(1, self.cfg.hidden_size)
        finished: list[tuple[float, list[int], float]] = []
        for t in range(max_len):
            k = len(hyps)
            y = torch.tensor([h[1][-1] if h[1] else BOS for h in hyps], dtype=torch.long)
            lo, state, feed = self.step(y, state, feed, enc.expand(k, -1, -1), mask.expand(k, -1), lengths.expand(k), t)
            lp = torch.log_softmax(lo, dim=1)
            lp[:, TGT_PAD] = -1e9
            lp[:, BOS] = -1e9
            base = torch.tensor([h[0] for h in hyps]).unsqueeze(1)
            total = (base + lp).flatten()
            top = torch.topk(total, min(2 * K, total.numel()))
            V = lp.shape[1]
            lp_list = lp.tolist()
            new, idx = [], []
            for score, flat in zip(top.values.tolist(), top.indices.tolist()):
                i, w = divmod(flat, V)
                cand = (score, hyps[i][1] + ([] if w == EOS else [w]), min(hyps[i][2], math.exp(lp_list[i][w])))
                if w == EOS:
                    finished.append(cand)
                else:
                    new.append(cand)
                    idx.append(i)
                if len(new) == K:
                    break
            # log-probabilities only fall: once no live hypothesis beats the best finished one, stop
            if not new or (finished and max(f[0] for f in finished) >= new[0][0]):
                break
            sel = torch.tensor(idx, dtype=torch.long)
            state = (state[0][:, sel], state[1][:, sel])
            feed = feed[sel]
            hyps = new
        pool = finished or hyps
        # plain sequence log-probability (OpenNMT's default, no length penalty): a per-token normalised
        # score prefers long encodings that pad a count ("NR NR NR R" for "the third right")
        best = max(pool, key=lambda h: h[0])
        return Decoded(best[1], math.exp(best[0]), best[2])


# ---------------------------------------------------------------------------------------------------- one instruction

class _OneBlasThread:
    """numpy's bundled OpenBLAS threads its mat-vecs above ~10k elements; for the tiny mat-vecs of one
    decoding step the thread hand-offs cost 3-4x the work. This context switches OpenBLAS to one thread
    and back (through its C API, as threadpoolctl does); where numpy's BLAS is not the bundled OpenBLAS
    it does nothing."""

    _api: tuple | None | bool = False  # False: not looked up yet; None: not available

    @classmethod
    def _lookup(cls):
        if cls._api is False:
            cls._api = None
            try:
                import ctypes
                import glob
                import os

                libs = glob.glob(os.path.join(os.path.dirname(np.__file__), os.pardir, "numpy.libs", "lib*openblas*"))
                for path in libs:
                    lib = ctypes.CDLL(path)
                    for prefix, suffix in (("scipy_openblas", "64_"), ("openblas", "64_"), ("openblas", "")):
                        get = getattr(lib, f"{prefix}_get_num_threads{suffix}", None)
                        put = getattr(lib, f"{prefix}_set_num_threads{suffix}", None)
                        if get is not None and put is not None:
                            put.argtypes = [ctypes.c_int]
                            cls._api = (get, put)
                            return cls._api
            except OSError:
                cls._api = None
        return cls._api

    def __enter__(self):
        api = self._lookup()
        self._prev = api[0]() if api else None
        if self._prev is not None and self._prev != 1:
            api[1](1)
        return self

    def __exit__(self, *exc):
        if self._prev is not None and self._prev != 1:
            self._api[1](self._prev)  # type: ignore[index]
        return False


def _lstm_rows(w: Tensor, hidden: int) -> np.ndarray:
    """PyTorch LSTM gate rows (i, f, g, o) -> float32 rows (i, f, o, g), the i, f, o rows halved:
    sigmoid(z) = 0.5 + 0.5 tanh(z / 2), so one tanh over all gates gives every activation."""
    a = w.detach().float().numpy()
    i, f, g, o = (a[k * hidden : (k + 1) * hidden] for k in range(4))
    return np.ascontiguousarray(np.concatenate([0.5 * i, 0.5 * f, 0.5 * o, g], axis=0), dtype=np.float32)


def _interleave(parts: list[np.ndarray], hidden: int) -> np.ndarray:
    """Gate rows of several LSTMs run side by side: (i_1, i_2, .., f_1, f_2, .., o_.., g_..)."""
    return np.concatenate([p[k * hidden : (k + 1) * hidden] for k in range(4) for p in parts], axis=0)


class GreedyOne:
    """Greedy decoding in numpy, from a trained :class:`Seq2Seq` (eval mode): one instruction, or the
    clauses of one instruction side by side.

    The same computation as :meth:`Seq2Seq.greedy`, without torch's per-op overhead (which dominates
    for a handful of short sources: one decoding step is ~40 tiny ops). Everything that does not depend
    on the source is computed once, here: the LSTM gates are fused into one matrix per layer (both
    encoder directions side by side, gate rows reordered so one ``tanh`` gives every activation), the
    first encoder layer's input projection is a table per source word and the decoder's per target
    word, and every weight is stored transposed for row-major products. Per call, the attention keys
    ``enc @ W_a`` are computed once; sources of different lengths run in one loop over the longest one
    (the padded steps only touch padded positions, which attention never reads; each source's final
    state is taken at its own last word). Results equal the torch decoder's up to float rounding
    (``tests/test_language_model.py`` checks the encodings). The weights are copied: build a new one
    after the model changes.

    ``compiled``: decode with the numba kernel of :mod:`kitti_lang.language.compiled` (the same
    computation compiled: the whole encoder path ~2.5x faster, 0.54 against 1.4 ms CPU per instruction
    in ``benchmarks/bench_nle.py``; the same encodings as this numpy path, the probabilities to float
    rounding, ``tests/test_language_compiled.py``) -- None (default): where numba imports, else in
    numpy; True: always (ImportError without numba); False: always in numpy (the reference)."""

    def __init__(self, model: Seq2Seq, compiled: bool | None = None):
        self._setup(model)
        self._kernel = None
        if compiled is not False:
            try:
                from kitti_lang.language.compiled import CompiledGreedy
            except ImportError:
                if compiled:
                    raise
            else:
                self._kernel = CompiledGreedy(self)

    @property
    def compiled(self) -> bool:
        """Whether decoding runs the compiled kernel (else numpy)."""
        return self._kernel is not None

    def _setup(self, model: Seq2Seq) -> None:
        cfg = model.cfg
        self.cfg = cfg
        self.feed = cfg.input_feeding
        H, L, E = cfg.hidden_size, cfg.num_layers, cfg.embedding_dim
        self.H, self.L = H, L
        f32 = lambda t: np.ascontiguousarray(t.detach().float().numpy(), dtype=np.float32)  # noqa: E731
        src_emb = f32(model.src_emb.weight)
        # encoder: per layer, the input weights of each direction placed in the fused gate layout
        # (gate blocks i, f, o, g of n = dirs x h units each, the forward units first), zero elsewhere
        enc, dirs = model.encoder, (2 if cfg.bidirectional_encoder else 1)
        h = enc.hidden_size
        n = h * dirs
        self.enc_h, self.dirs, self.n = h, dirs, n
        self.enc_layers = []
        for layer in range(L):
            sfx = [f"_l{layer}", f"_l{layer}_reverse"][:dirs]
            w_ih = [_lstm_rows(getattr(enc, "weight_ih" + x), h) for x in sfx]
            w_hh = [_lstm_rows(getattr(enc, "weight_hh" + x), h) for x in sfx]
            bias = [_lstm_rows(getattr(enc, "bias_ih" + x) + getattr(enc, "bias_hh" + x), h) for x in sfx]
            w_in, b_in = [], []
            for d in range(dirs):
                w = np.zeros((4 * n, w_ih[d].shape[1]), dtype=np.float32)
                b = np.zeros(4 * n, dtype=np.float32)
                for k in range(4):
                    w[k * n + d * h : k * n + (d + 1) * h] = w_ih[d][k * h : (k + 1) * h]
                    b[k * n + d * h : k * n + (d + 1) * h] = bias[d][k * h : (k + 1) * h]
                w_in.append(np.ascontiguousarray(w.T))
                b_in.append(b)
            rec = _interleave([np.pad(w, ((0, 0), (d * h, (dirs - 1 - d) * h))) for d, w in enumerate(w_hh)], h)
            rec_t = np.ascontiguousarray(rec.T, dtype=np.float32)  # (n, 4n)
            if layer == 0:  # a table per source word and direction: (V, 4n)
                tabs = [np.ascontiguousarray(src_emb @ w + b) for w, b in zip(w_in, b_in)]
                self.enc_layers.append((tabs, None, rec_t))
            else:
                self.enc_layers.append((np.ascontiguousarray(np.concatenate(w_in, 1)), sum(b_in), rec_t))
        # decoder: layer 0 input = [target embedding; feed]; the embedding part is a table per target id
        dec = model.decoder
        self.dec_layers = []
        for layer in range(L):
            w_ih = _lstm_rows(getattr(dec, f"weight_ih_l{layer}"), H)
            w_hh = _lstm_rows(getattr(dec, f"weight_hh_l{layer}"), H)
            b = _lstm_rows(getattr(dec, f"bias_ih_l{layer}") + getattr(dec, f"bias_hh_l{layer}"), H)
            if layer == 0:
                self.tgt_table = np.ascontiguousarray(f32(model.tgt_emb.weight) @ w_ih[:, :E].T + b)  # (V, 4H)
                # with input feeding, layer 0 also reads the previous attentional state (w_ih[:, E:])
                w0 = np.concatenate([w_ih[:, E:], w_hh], 1) if self.feed else w_hh
                self.dec_layers.append((np.ascontiguousarray(w0.T), None))
            else:
                self.dec_layers.append((np.ascontiguousarray(np.concatenate([w_ih, w_hh], 1).T), b))
        at = model.attn
        self.mode, self.D = at.mode, at.D
        self.W_a = f32(at.W_a.weight)
        self.W_p_t = np.ascontiguousarray(f32(at.W_p.weight).T)
        self.v_p = f32(at.v_p.weight)[0]
        self.W_c_t = np.ascontiguousarray(f32(at.W_c.weight).T)  # (2H, H) on [ctx; h]
        self.W_out_t = np.ascontiguousarray(f32(model.out.weight).T)
        self.b_out = f32(model.out.bias)
        self.neg_v_p = -self.v_p  # exp(-(t . v_p)) = exp(t . -v_p), the same bits
        self.neg_two_sigma2 = np.array(-2.0 * (self.D / 2.0) ** 2, dtype=np.float32)
        # the window test |d| <= D is made as d d <= D^2: the same decision for every float32 d when D^2 is
        # exact (D <= 4096; a larger window holds every position of a source of a few hundred words anyway)
        self.D2 = np.array(self.D * self.D, dtype=np.float32)
        self.tgt_gates = np.ascontiguousarray(self.tgt_table.reshape(-1, 4, H))  # (V, 4 gates, H)
        self.dec_biases = [None if b is None else b.reshape(4, 1, H) for _, b in self.dec_layers]

    def decode(self, ids: list[int], max_len: int = DECODE_STEPS) -> Decoded:
        """Source ids of one instruction (no padding) -> the greedy encoding, like Seq2Seq.greedy."""
        return self.decode_many([ids], max_len)[0]

    def decode_many(self, sources: list[list[int]], max_len: int = DECODE_STEPS) -> list[Decoded]:
        """Greedy decoding of several sources (the clauses of an instruction) side by side: one loop over
        the longest source and the longest encoding, each step a small matrix product."""
        sources = [s or [UNK] for s in sources]
        if self._kernel is not None:
            return self._decode_compiled(sources, max_len)
        with _OneBlasThread():
            return self._decode_many(sources, max_len)

    def _decode_compiled(self, sources: list[list[int]], max_len: int) -> list[Decoded]:
        toks, steps, _, prob, min_prob = self._kernel(sources, max_len)
        out = []
        for seq, k, p, lo in zip(toks.tolist(), steps.tolist(), prob.tolist(), min_prob.tolist()):
            out.append(Decoded(seq[: k - 1] if k and seq[k - 1] == EOS else seq[:k], p, lo))
        return out

    def _encode_many(self, sources: list[list[int]]):
        """-> enc (B, S, H) (rows past a source's length are padding), per-layer (h, c) (B, H), lengths.
        Both directions run in one pass (:func:`_lstm_pass`): pass step k reads word k forwards and,
        backwards, word len - 1 - k of each source. The loop works in pass order (S, B, ..); a layer's
        input projection is one product over all steps, on the rows in source order (B, S) as the
        layer's input reads (a product over the rows in another order may round differently)."""
        ix = _pass_index(tuple(len(s) for s in sources))
        if ix.B == 1 and self.dirs == 2:
            return self._encode_one(sources[0], ix)
        B, S = ix.B, ix.S
        ids = np.zeros((S, B), dtype=np.int64)  # pass order: ids[k, b] = word k of source b
        for b, s in enumerate(sources):
            ids[: len(s), b] = s
        dirs, h, n = self.dirs, self.enc_h, self.n
        finals = []
        out = None
        for layer, (w_in, b_in, rec_t) in enumerate(self.enc_layers):
            if layer == 0:
                xp = w_in[0][ids]  # (S, B, 4n)
                if dirs == 2:
                    xp += w_in[1][ids.reshape(-1)[ix.rev_ids]].reshape(S, B, 4 * n)
            else:
                proj = _words_order(out, ix, dirs, h).reshape(B * S, n) @ w_in  # (B S, dirs 4n)
                xp = proj[ix.to_sb, : 4 * n] if dirs == 1 else proj[ix.to_sb, : 4 * n] + proj[ix.rev_sb, 4 * n :]
                xp = (xp + b_in).reshape(S, B, 4 * n)
            out, c_last = _lstm_pass(xp, rec_t, n, ix.ends)
            finals.append((out[ix.last, ix.rows], c_last))  # each source's state after its last word
        return _words_order(out, ix, dirs, h), finals, ix

    def _encode_one(self, source: list[int], ix: "_PassIndex"):
        """:meth:`_encode_many` of one source, bidirectional: the same arithmetic, the backward direction's
        reordering as reversed views instead of gathers."""
        S, h, n = len(source), self.enc_h, self.n
        ids = np.array(source, dtype=np.int64)
        finals = []
        out = x = None
        for layer, (w_in, b_in, rec_t) in enumerate(self.enc_layers):
            if layer == 0:
                xp = w_in[0][ids]
                xp += w_in[1][ids[::-1]]
            else:
                proj = x @ w_in  # (S, 8n)
                xp = proj[:, : 4 * n] + proj[::-1, 4 * n :]
                xp += b_in
            out, c_last = _lstm_pass(xp.reshape(S, 1, 4 * n), rec_t, n, ix.ends)
            finals.append((out[S - 1], c_last))
            x = np.concatenate([out[:, 0, :h], out[::-1, 0, h:]], axis=1)  # (S, n) by word
        return x[None], finals, ix

    def _decode_many(self, sources: list[list[int]], max_len: int) -> list[Decoded]:
        run = _DecodeRun(self, *self._encode_many(sources), max_len)
        if run.B == 1:  # one source: the stop test on a Python int
            y = BOS
            for t in range(max_len):
                y = run.step(t, y)
                if y == EOS:
                    break
        else:
            y = np.full(run.B, BOS, dtype=np.int64)
            done = np.zeros(run.B, dtype=bool)
            for t in range(max_len):
                y = run.step(t, y)
                done |= y == EOS
                if done.all():
                    break
        return _decoded(run.logits[: t + 1])


class _DecodeRun:
    """The buffers of one greedy decode (B sources) and its step. The layers' hidden states live side
    by side in one row, ``hb`` = (h~ | h_0 | .. | h_{L-1}) with h~ the attentional state fed to layer 0
    (input feeding only), so that each layer's input [below; own] is a slice of it, written in place by
    the layer below; each layer's gates and cell state use the (i, f)·(g, c) buffers of
    :func:`_lstm_pass`, two of them in turn."""

    def __init__(self, one: "GreedyOne", enc: np.ndarray, state, ix: "_PassIndex", max_len: int):
        H, L = one.H, one.L
        B, S = enc.shape[0], enc.shape[1]
        self.one, self.B, self.H, self.enc = one, B, H, enc
        self.keys_t = np.ascontiguousarray((enc @ one.W_a).transpose(0, 2, 1))  # (B, H, S): scores = h . (enc_s W_a)
        self.last, self.real, self.pos = ix.last_f, ix.real, ix.pos
        self.hb = hb = np.zeros((B, (L + 1) * H), dtype=np.float32)
        self.gates = np.zeros((L, 2, 5, B, H), dtype=np.float32)  # per layer two buffers of _lstm_pass's layout
        for layer, (h, c) in enumerate(state):
            hb[:, (layer + 1) * H : (layer + 2) * H] = h
            self.gates[layer, 0, 4] = c
        self.ac = np.empty((B, 2 * H), dtype=np.float32)  # [ctx; h] of the attention
        self.logits = np.empty((max_len, B, len(one.b_out)), dtype=np.float32)
        self.m, self.q = np.empty((B, 4 * H), dtype=np.float32), np.empty((B, H), dtype=np.float32)
        self.m_gates = self.m.reshape(B, 4, H).transpose(1, 0, 2)
        self.prod, self.th = np.empty((2, B, H), dtype=np.float32), np.empty((B, H), dtype=np.float32)
        self.d = np.empty((B, S), dtype=np.float32)
        self.inside = np.empty((B, S), dtype=bool)
        self.scores = np.empty((B, S), dtype=np.float32)
        self.feed = hb[:, :H] if one.feed else np.empty((B, H), dtype=np.float32)
        # the layers' inputs: [h~; h_0] (input feeding) or h_0 for layer 0, [h_{l-1}; h_l] above it
        ins = [hb[:, : 2 * H] if one.feed else hb[:, H : 2 * H]] + [hb[:, k * H : (k + 2) * H] for k in range(1, L)]
        if B == 1:  # one source: vector-matrix products (np.dot) on 1-D rows
            self.mm, v = np.dot, (lambda a: a[0])
        else:  # several: a stack of vector-matrix products
            self.mm, v = np.matmul, (lambda a: a[:, None, :])
        self.ins, self.m_out, self.x = [v(a) for a in ins], v(self.m), hb[:, L * H :]
        self.x_in, self.q_out, self.q_in, self.ac_in = v(self.x), v(self.q), v(self.q), v(self.ac)
        self.feed_out, self.feed_in = v(self.feed), v(self.feed)

    def step(self, t: int, y):
        """One decoding step from the previous tokens ``y`` (an int for one source) -> the next tokens;
        writes the step's logits to ``self.logits[t]``."""
        one, H, mm, m_gates, prod, th, half = self.one, self.H, self.mm, self.m_gates, self.prod, self.th, _HALF
        hb = self.hb
        for layer, (w_t, _) in enumerate(one.dec_layers):
            g = self.gates[layer, t & 1]
            gates, sig = g[:4], g[:3]
            mm(self.ins[layer], w_t, out=self.m_out)
            if layer:
                np.add(m_gates, one.dec_biases[layer], out=gates)
            elif self.B == 1:
                np.add(m_gates, one.tgt_gates[y][:, None, :], out=gates)
            else:
                np.add(m_gates, one.tgt_gates[y].transpose(1, 0, 2), out=gates)
            np.tanh(gates, out=gates)
            np.multiply(sig, half, out=sig)
            np.add(sig, half, out=sig)
            c = self.gates[layer, 1 - (t & 1), 4]
            np.multiply(g[0:2], g[3:5], out=prod)  # (i g, f c)
            np.add(prod[1], prod[0], out=c)
            np.tanh(c, out=th)
            np.multiply(th, g[2], out=hb[:, (layer + 1) * H : (layer + 2) * H])
        self._attend(t)
        mm(self.ac_in, one.W_c_t, out=self.feed_out)
        np.tanh(self.feed, out=self.feed)
        logits = self.logits[t]
        mm(self.feed_in, one.W_out_t, out=logits[0] if self.B == 1 else logits[:, None, :])
        logits += one.b_out
        if self.B == 1:
            return int(logits[0, EOS:].argmax()) + EOS  # <pad> and <bos> are never predicted
        return np.argmax(logits[:, EOS:], axis=1) + EOS

    def _attend(self, t: int) -> None:
        """Local attention of the top layer's state over the source -> ``self.ac`` = [ctx; h]."""
        one, x, ac, H = self.one, self.x, self.ac, self.H
        scores = self.scores
        np.matmul(x[:, None, :], self.keys_t, out=scores[:, None, :])
        if one.mode == "global":
            sc = np.where(self.real, scores, _NEG_INF)
        else:
            d = self.d
            if one.mode == "local-p":
                self.mm(self.x_in, one.W_p_t, out=self.q_out)
                np.tanh(self.q, out=self.q)
                r = self.q @ one.neg_v_p
                np.exp(r, out=r)
                if self.B == 1:  # float32 scalars: the same arithmetic as on the (1,) arrays
                    np.subtract(self.pos, self.last[0] / (r[0] + _ONE32), out=d)
                else:
                    np.add(r, _ONE, out=r)
                    np.divide(self.last, r, out=r)
                    np.subtract(self.pos, r[:, None], out=d)
            else:
                np.subtract(self.pos, np.minimum(np.float32(t), self.last)[:, None], out=d)
            np.multiply(d, d, out=d)
            np.less_equal(d, one.D2, out=self.inside)  # |d| <= D, as d d <= D^2 (the same for float32 d, D^2 exact)
            sc = np.where(self.inside, scores, _NEG_INF)
        np.subtract(sc, np.maximum.reduce(sc, 1, keepdims=True), out=sc)
        np.exp(sc, out=sc)
        np.divide(sc, np.add.reduce(sc, 1, keepdims=True), out=sc)
        if one.mode != "global":
            np.divide(d, one.neg_two_sigma2, out=d)  # -(d d) / (2 sigma^2)
            np.exp(d, out=d)
            np.multiply(sc, d, out=sc)
        np.matmul(sc[:, None, :], self.enc, out=ac[:, None, :H])
        ac[:, H:] = x


def _words_order(out: np.ndarray, ix: "_PassIndex", dirs: int, h: int) -> np.ndarray:
    """An encoder layer's states (S, B, n) in pass order -> (B, S, n) by word: the forward units of
    word s, then the backward ones."""
    S, B, n = out.shape
    flat = out.reshape(S * B, n)
    x = flat[ix.from_f] if dirs == 1 else np.concatenate([flat[ix.from_f, :h], flat[ix.from_b, h:]], axis=1)
    return x.reshape(B, S, n)


class _PassIndex(NamedTuple):
    """Where an encoder pass over sources of these lengths reads and writes (:func:`_pass_index`)."""

    B: int
    S: int
    lens: np.ndarray  # (B,)
    rows: np.ndarray  # arange(B)
    last: np.ndarray  # lens - 1
    rev_ids: np.ndarray  # (S B): flat (k, b) -> flat (rev[k, b], b) of an (S, B) array
    to_sb: np.ndarray  # (S B): row of the (B S) array of (b, s) = (b, k), in pass order
    rev_sb: np.ndarray  # (S B): .. of (b, rev[k, b])
    from_f: np.ndarray  # (B S): row of the (S B) states of (k, b) = (s, b): the forward state at word s
    from_b: np.ndarray  # (B S): .. of (rev[s, b], b): the backward state at word s
    last_f: np.ndarray  # lens - 1 as float32 (the local attention's last position)
    real: np.ndarray  # (B, S): word s of source b exists
    pos: np.ndarray  # (B, S): s as float32 where the word exists, inf past the end (outside every window)
    ends: tuple[tuple[int, np.ndarray], ...]  # (step, the sources whose last word it is)


@functools.lru_cache(maxsize=4096)
def _pass_index(lengths: tuple[int, ...]) -> _PassIndex:
    """The index arrays of an encoder pass (they depend on the lengths only). The backward direction
    reads each source from its own end: pass step k reads word rev[k, b] = len_b - 1 - k (k itself on
    padding). The arrays are read-only (shared between calls)."""
    B, S = len(lengths), max(lengths)
    lens = np.array(lengths, dtype=np.int64)
    rows, ar = np.arange(B), np.arange(S)
    rev = np.where(ar[:, None] < lens[None, :], lens[None, :] - 1 - ar[:, None], ar[:, None])  # (S, B)
    pos = np.arange(S, dtype=np.float32)[None, :]
    real = pos < lens[:, None]
    ix = _PassIndex(B, S, lens, rows, lens - 1, (rev * B + rows[None, :]).reshape(-1),
                    (rows[None, :] * S + ar[:, None]).reshape(-1), (rows[None, :] * S + rev).reshape(-1),
                    (ar[None, :] * B + rows[:, None]).reshape(-1), (rev.T * B + rows[:, None]).reshape(-1),
                    (lens - 1).astype(np.float32), real, np.where(real, pos, np.float32(np.inf)),
                    tuple((int(k), np.flatnonzero(lens - 1 == k)) for k in np.unique(lens - 1)))
    for a in ix[2:-1] + tuple(r for _, r in ix.ends):
        a.flags.writeable = False
    return ix

def _lstm_pass(xp: np.ndarray, rec_t: np.ndarray, n: int, ends) -> tuple[np.ndarray, np.ndarray]:
    """The recurrence of one fused encoder layer over its input projections xp (S, B, 4n) -> hidden
    states (S, B, n) and each source's cell state after its last word (B, n); ``ends``: (step, sources
    whose last word it is) pairs.

    Two step buffers (2, 5, B, n) take turns: step k's gates are ``buf[k % 2, :4]`` (i, f, o, g), each a
    block over the sources, and it writes its cell state to ``buf[(k + 1) % 2, 4]``, where step k + 1
    reads it, so that f * c and i * g are one product, ``buf[.., 0:2] * buf[.., 3:5]``, every
    elementwise operation runs on a contiguous block, and the views of a step are made once per call.
    The recurrent products are vector-matrix products (np.dot) for one source, a stack of them
    (np.matmul) for several: for a few rows 2-3x faster than one small OpenBLAS GEMM."""
    S, B = xp.shape[0], xp.shape[1]
    xp = np.ascontiguousarray(xp.reshape(S, B, 4, n).transpose(0, 2, 1, 3))  # (S, 4, B, n)
    out = np.empty((S, B, n), dtype=np.float32)
    buf = np.empty((2, 5, B, n), dtype=np.float32)
    m = np.empty((B, 4 * n), dtype=np.float32)
    m_gates = m.reshape(B, 4, n).transpose(1, 0, 2)  # (4, B, n) view
    prod = np.empty((2, B, n), dtype=np.float32)
    th = np.empty((B, n), dtype=np.float32)
    c_last = np.empty((B, n), dtype=np.float32)
    if B == 1:
        mul, m_ins, m_out = np.dot, [o[0] for o in out], m[0]
    else:
        mul, m_ins, m_out = np.matmul, [o[:, None, :] for o in out], m[:, None, :]
    # per buffer: gates, the sigmoid gates, (i, f), (g, c), o, and the cell state it writes
    views = [(g[:4], g[:3], g[0:2], g[3:5], g[2], other[4]) for g, other in ((buf[0], buf[1]), (buf[1], buf[0]))]
    xs, outs, ends_at = list(xp), list(out), dict(ends)
    tanh, multiply, add, half = np.tanh, np.multiply, np.add, _HALF
    gates, sig, i_f, g_c, o, c = views[0]  # step 0: the initial state is zero
    tanh(xs[0], out=gates)
    multiply(sig, half, out=sig)
    add(sig, half, out=sig)
    multiply(i_f[0], g_c[0], out=c)
    tanh(c, out=th)
    multiply(th, o, out=outs[0])
    for k in range(S):
        if k:
            gates, sig, i_f, g_c, o, c = views[k & 1]
            mul(m_ins[k - 1], rec_t, out=m_out)
            add(m_gates, xs[k], out=gates)
            tanh(gates, out=gates)
            multiply(sig, half, out=sig)
            add(sig, half, out=sig)
            multiply(i_f, g_c, out=prod)  # (i g, f c)
            add(prod[1], prod[0], out=c)
            tanh(c, out=th)
            multiply(th, o, out=outs[k])
        rows = ends_at.get(k)
        if rows is not None:
            c_last[rows] = c[rows]
    return out, c_last


#: constants as 0-d float32 arrays: the same arithmetic as np.float32 scalars, with less call overhead
_HALF = np.array(0.5, dtype=np.float32)
_ONE = np.array(1.0, dtype=np.float32)
_ONE32 = np.float32(1.0)
_NEG_INF = np.array(-np.inf, dtype=np.float32)


def _decoded(lo: np.ndarray) -> list[Decoded]:
    """The greedy decodes of the (T, B, V) logits of T steps of B sources: tokens up to EOS, and from the
    log-probabilities of the chosen tokens the confidence (their product and their minimum)."""
    T, B, V = lo.shape
    best = np.argmax(lo[:, :, EOS:], axis=2)
    best += EOS
    m = np.maximum.reduce(lo, 2)
    chosen = lo.reshape(T * B, V)[np.arange(T * B), best.reshape(-1)].reshape(T, B)
    e = lo - m[:, :, None]
    np.exp(e, out=e)
    lp = chosen - m
    lp -= np.log(np.add.reduce(e, 2))
    outs = []
    steps = best.T.tolist()
    lp_t = lp.T.astype(np.float64)
    for b in range(B):
        seq = steps[b]
        k = seq.index(EOS) + 1 if EOS in seq else len(seq)
        lps = lp_t[b, :k]
        outs.append(Decoded(seq[: k - 1] if EOS in seq else seq, math.exp(float(lps.sum())), float(np.exp(lps).min())))
    return outs


def count_parameters(model: nn.Module) -> int:
    return sum(p.numel() for p in model.parameters())
