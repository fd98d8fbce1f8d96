"""Greedy NLE decoding compiled with numba: the only module of kitti_lang that imports numba.

:class:`~kitti_lang.language.model.GreedyOne` decodes one instruction (the clauses of one instruction side
by side) in numpy; at that size the time goes into numpy's per-call overhead (~550 tiny calls per
instruction), not into arithmetic. :func:`greedy_many` is the same computation as one compiled kernel:
for each source the encoder's LSTM passes, then the greedy decoder loop with its local attention, on the
weight arrays GreedyOne prepares (the per-word input tables, the gate rows reordered and halved, the
transposed weights; :class:`CompiledGreedy`). GreedyOne calls it where numba imports and falls back to
its numpy code (the reference) otherwise.

The arithmetic is float32, in the numpy path's order of operations (sigmoid as 0.5 tanh(z/2) + 0.5 on the
halved gate rows, f c + i g, m + bias, (chosen - max) - log(sum exp)), without fastmath: no
reassociation, no fused multiply-add. It differs from numpy's in the last bits in two places: a
vector-matrix product is summed over the rows in order (OpenBLAS, behind numpy's products, blocks its
sums and fuses multiply-adds), and tanh is computed in float64 and rounded (:func:`_tanh`: the correctly
rounded value, where numpy's float32 tanh is an ulp off it for about a quarter of inputs; exp and log
are libm's float32 ones). The probabilities agree with the numpy path's to ~1e-6, the encodings wherever
the best token is not a near tie (``tests/test_language_compiled.py``).

Compiled once per machine: ``cache=True`` with the cache under the kitti-lang cache folder
(``$NUMBA_CACHE_DIR`` where set, else :func:`kitti_lang.config.cache_dir` / ``numba``, which this module
puts in ``$NUMBA_CACHE_DIR`` for numba and the processes started from this one), not numba's default
``__pycache__`` beside this file, which an installed package may not be able to write. The first call
compiles (~12 s; ``make setup`` does it once) or loads the cache (~0.8 s with numba's import, which
imports scipy.linalg).
"""

from __future__ import annotations

import math
import os

import numpy as np

from kitti_lang.errors import ModelError


def _use_kitti_lang_cache() -> None:
    """Point numba's cache at the kitti-lang cache folder unless NUMBA_CACHE_DIR is set (before numba is
    imported, so that its config reads it; if numba is imported already, reload its config)."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return
    try:
        from kitti_lang.config import cache_dir

        os.environ["NUMBA_CACHE_DIR"] = str(cache_dir() / "numba")
    except Exception:  # no writable cache folder: numba's own default (or no caching, with its warning)
        return


_use_kitti_lang_cache()

import numba  # noqa: E402

numba.core.config.reload_config()

# error_model "numpy": a float division by zero gives inf/nan as in numpy instead of raising, so that no
# division carries a branch (which would keep the loops around it from being vectorised)
_jit = numba.njit(cache=True, fastmath=False, nogil=True, error_model="numpy")

#: 1 / (k + 1)!, k = 0..15: expm1(z) = z (1 + z/2! + z^2/3! + ..), to 1e-17 for |z| < 0.57
_EXPM1_C = tuple(1.0 / math.factorial(k + 1) for k in range(16))
_HALF = np.float32(0.5)
_ONE = np.float32(1.0)
_ZERO = np.float32(0.0)
_NEG_INF = np.float32(-np.inf)
#: target ids (model.py: TGT_PAD, BOS, EOS = 0, 1, 2); <pad> and <bos> are never predicted
_BOS, _EOS = 1, 2
#: attention modes, as GreedyOne's ``mode`` strings map to them (:data:`MODES`)
MODES = {"local-p": 0, "local-m": 1, "global": 2}


@_jit
def _vecmat(v, w, out):
    """out = v @ w (v (R,), w (R, C)), each output summed over the rows of w in order: four rows at a time,
    each output held in a register across them (the same sum, one load and store of it per four rows)."""
    R, C = w.shape
    for j in range(C):
        out[j] = _ZERO
    i = 0
    while i + 4 <= R:
        a0, a1, a2, a3 = v[i], v[i + 1], v[i + 2], v[i + 3]
        for j in range(C):
            acc = out[j] + a0 * w[i, j]
            acc = acc + a1 * w[i + 1, j]
            acc = acc + a2 * w[i + 2, j]
            out[j] = acc + a3 * w[i + 3, j]
        i += 4
    while i < R:
        a0 = v[i]
        for j in range(C):
            out[j] = out[j] + a0 * w[i, j]
        i += 1


@_jit
def _tanh(x):
    """tanh of a float32, computed in float64 and rounded: the correctly rounded float32 value except in
    rare double-rounding cases (libm's and numpy's float32 tanh are within an ulp of it). Branch free, so
    that a loop of them vectorises: with z = -2 |x| / 32, u = expm1(z) by its Taylor series (|z| < 0.57),
    five squarings (1 + u)^2 - 1 = u (2 + u) give expm1(-2 |x|) without cancellation, and
    tanh |x| = -expm1(-2 |x|) / (2 + expm1(-2 |x|)). |x| is clamped at 9.1, where tanh rounds to 1."""
    a = min(abs(np.float64(x)), 9.1)
    z = a * -0.0625
    u = _EXPM1_C[15]
    for k in range(14, -1, -1):
        u = u * z + _EXPM1_C[k]
    u = u * z
    for _ in range(5):
        u = u * (2.0 + u)
    return np.float32(math.copysign(-u / (2.0 + u), x))


@_jit
def _cell(gates, c, h_out, n):
    """One LSTM cell update on the gate layout (i/2, f/2, o/2, g) of n units each: gates (4n) the
    pre-activations (activated in place), c (n) the cell state (updated), h_out (n) <- the new state."""
    for j in range(4 * n):
        gates[j] = _tanh(gates[j])
    for j in range(3 * n):
        gates[j] = gates[j] * _HALF + _HALF  # sigmoid(z) = 0.5 tanh(z / 2) + 0.5 (two roundings, as numpy)
    for j in range(n):
        cj = gates[n + j] * c[j] + gates[j] * gates[3 * n + j]
        c[j] = cj
        h_out[j] = _tanh(cj) * gates[2 * n + j]


@_jit
def _lstm_dir(xp, rec, backward, out, d0, c):
    """One direction of an encoder layer: xp (S, 4h) its input projections by word, rec (h, 4h) its
    recurrent weights; backward: from the last word to the first -> out[s, d0 : d0 + h] its state at word
    s, c (h) its cell state after its last step."""
    S, h4 = xp.shape
    h = h4 // 4
    m = np.empty(h4, dtype=np.float32)
    gates = np.empty(h4, dtype=np.float32)
    for j in range(h):
        c[j] = _ZERO
    prev = 0
    for k in range(S):
        s = S - 1 - k if backward else k
        if k == 0:  # the initial state is zero: the gates are the input projection
            for j in range(h4):
                gates[j] = xp[s, j]
        else:
            _vecmat(out[prev, d0 : d0 + h], rec, m)
            for j in range(h4):
                gates[j] = m[j] + xp[s, j]
        _cell(gates, c, out[s, d0 : d0 + h], h)
        prev = s


@_jit
def _encode(ids, tabs, recs, wins, bins, enc, h0, c0):
    """The encoder on one source's ids (S,) -> enc (S, n) by word (the forward units of word s, then the
    backward ones), h0, c0 (L, n): each layer's final state (forwards after the last word, backwards
    after the first). Per direction d of h units: tabs[d] (V, 4h) the first layer's input projection
    per word, recs[layer, d] (h, 4h), wins[layer - 1, d] (n, 4h) and bins[layer - 1, d] (4h) the
    recurrent and input weights and the input bias."""
    S = ids.shape[0]
    L, dirs, h, h4 = recs.shape
    xp = np.empty((dirs, S, h4), dtype=np.float32)
    c = np.empty(h, dtype=np.float32)
    for layer in range(L):
        for d in range(dirs):  # the input projections, from the layer below's states (in enc) or the table
            for s in range(S):
                if layer == 0:
                    for j in range(h4):
                        xp[d, s, j] = tabs[d, ids[s], j]
                else:
                    _vecmat(enc[s], wins[layer - 1, d], xp[d, s])
                    for j in range(h4):
                        xp[d, s, j] = xp[d, s, j] + bins[layer - 1, d, j]
        for d in range(dirs):
            _lstm_dir(xp[d], recs[layer, d], d == 1, enc, d * h, c)
            last = 0 if d == 1 else S - 1
            for j in range(h):
                h0[layer, d * h + j] = enc[last, d * h + j]
                c0[layer, d * h + j] = c[j]


@_jit
def _attend(x, enc, keys_t, t, mode, W_p_t, neg_v_p, D2, neg_two_sigma2, q, d, sc, ac):
    """Local (or global) attention of the top state x (H,) over enc (S, H) with keys_t = (enc W_a)^T
    (H, S) -> ac (2H) = [ctx; x]. q (H), d, sc (S) are work buffers."""
    S, H = enc.shape
    _vecmat(x, keys_t, sc)
    if mode != 2:
        if mode == 0:  # local-p: p = last * sigmoid(v_p . tanh(W_p x)) = last / (1 + exp(-v_p . tanh(W_p x)))
            _vecmat(x, W_p_t, q)
            r = _ZERO
            for j in range(H):
                r += _tanh(q[j]) * neg_v_p[j]
            p = np.float32(S - 1) / (np.exp(r) + _ONE)
        else:  # local-m: p = min(t, last)
            p = min(np.float32(t), np.float32(S - 1))
        for s in range(S):
            ds = np.float32(s) - p
            d[s] = ds * ds
            if not d[s] <= D2:  # |d| <= D, as d d <= D^2 (numpy path: the same test)
                sc[s] = _NEG_INF
    mx = sc[0]
    for s in range(1, S):
        mx = max(mx, sc[s])
    tot = _ZERO
    for s in range(S):
        sc[s] = np.exp(sc[s] - mx)
        tot += sc[s]
    for s in range(S):
        sc[s] = sc[s] / tot
        if mode != 2:
            sc[s] = sc[s] * np.exp(d[s] / neg_two_sigma2)  # the Gaussian exp(-(d d) / (2 sigma^2))
    for j in range(H):
        ac[j] = _ZERO
    for s in range(S):
        a = sc[s]
        for j in range(H):
            ac[j] += a * enc[s, j]
    for j in range(H):
        ac[H + j] = x[j]


@_jit
def _log_prob(logits, y):
    """log softmax(logits)[y] as the numpy path computes it: (chosen - max) - log(sum exp(logits - max))."""
    V = logits.shape[0]
    m = logits[0]
    for v in range(1, V):
        m = max(m, logits[v])
    tot = _ZERO
    for v in range(V):
        tot += np.exp(logits[v] - m)
    return (logits[y] - m) - np.log(tot)


@_jit
def _layer_step(layer, hb, c, H, feed, tgt_table, y, dec_w0, dec_wup, dec_bup, m):
    """Decoder layer ``layer`` of one step: its input [below; own] from hb = (h~ | h_0 | .. | h_{L-1}),
    its new state written back there."""
    if layer == 0:
        lo = 0 if feed else H
        _vecmat(hb[lo : 2 * H], dec_w0, m)
        for j in range(4 * H):
            m[j] = m[j] + tgt_table[y, j]
    else:
        _vecmat(hb[layer * H : (layer + 2) * H], dec_wup[layer - 1], m)
        b = dec_bup[layer - 1]
        for j in range(4 * H):
            m[j] = m[j] + b[j]
    _cell(m, c[layer], hb[(layer + 1) * H : (layer + 2) * H], H)


@_jit
def _decode(enc, h0, c0, max_len, feed, tgt_table, dec_w0, dec_wup, dec_bup, W_a, mode, W_p_t, neg_v_p, D2,
            neg_two_sigma2, W_c_t, W_out_t, b_out, toks, lps):
    """Greedy decoding of one encoded source -> the number of steps run; toks, lps (max_len,) <- each
    step's token and its log-probability (float32)."""
    S, H = enc.shape
    L, V = h0.shape[0], b_out.shape[0]
    keys, keys_t = np.empty(H, dtype=np.float32), np.empty((H, S), dtype=np.float32)
    for s in range(S):  # scores = h . (enc_s W_a), as a vector-matrix product over (enc W_a)^T
        _vecmat(enc[s], W_a, keys)
        for j in range(H):
            keys_t[j, s] = keys[j]
    hb = np.zeros((L + 1) * H, dtype=np.float32)
    c = c0.copy()
    for layer in range(L):
        hb[(layer + 1) * H : (layer + 2) * H] = h0[layer]
    m = np.empty(4 * H, dtype=np.float32)
    q, d, sc = np.empty(H, dtype=np.float32), np.empty(S, dtype=np.float32), np.empty(S, dtype=np.float32)
    ac, logits = np.empty(2 * H, dtype=np.float32), np.empty(V, dtype=np.float32)
    h_t = hb[:H] if feed else np.empty(H, dtype=np.float32)  # the attentional state (fed back with feeding)
    y, steps = np.int64(_BOS), 0  # int64 throughout (a literal would compile the callees twice)
    for t in range(max_len):
        for layer in range(L):
            _layer_step(layer, hb, c, H, feed, tgt_table, y, dec_w0, dec_wup, dec_bup, m)
        _attend(hb[L * H :], enc, keys_t, t, mode, W_p_t, neg_v_p, D2, neg_two_sigma2, q, d, sc, ac)
        _vecmat(ac, W_c_t, h_t)
        for j in range(H):
            h_t[j] = _tanh(h_t[j])
        _vecmat(h_t, W_out_t, logits)
        y = np.int64(_EOS)
        for v in range(V):
            logits[v] = logits[v] + b_out[v]
            if v > _EOS and logits[v] > logits[y]:  # the first best, as argmax
                y = v
        toks[t], lps[t] = y, _log_prob(logits, y)
        steps = t + 1
        if y == _EOS:
            break
    return steps


@_jit
def greedy_many(ids, lens, max_len, tabs, recs, wins, bins, feed, tgt_table, dec_w0, dec_wup, dec_bup, W_a, mode,
                W_p_t, neg_v_p, D2, neg_two_sigma2, W_c_t, W_out_t, b_out):
    """Greedy decoding of B sources, their ids (lens[b] >= 1 of source b) one after another in ids ->
    toks (B, max_len) int64 (each step's token), steps (B,) int64 (steps run: up to and including <eos>,
    or max_len), lps (B, max_len) float32 (each step's log-probability), and from them, in float64 as the
    numpy path's ``_decoded``: prob (B,) = exp(sum lps), min_prob (B,) = min exp(lps)."""
    B = lens.shape[0]
    L, n = recs.shape[0], recs.shape[1] * recs.shape[2]
    toks = np.zeros((B, max_len), dtype=np.int64)
    lps = np.zeros((B, max_len), dtype=np.float32)
    steps = np.zeros(B, dtype=np.int64)
    prob, min_prob = np.empty(B, dtype=np.float64), np.empty(B, dtype=np.float64)
    h0, c0 = np.empty((L, n), dtype=np.float32), np.empty((L, n), dtype=np.float32)
    start = 0
    for b in range(B):
        src = ids[start : start + lens[b]]
        start += lens[b]
        enc = np.empty((src.shape[0], n), dtype=np.float32)
        _encode(src, tabs, recs, wins, bins, enc, h0, c0)
        k = _decode(enc, h0, c0, max_len, feed, tgt_table, dec_w0, dec_wup, dec_bup, W_a, mode, W_p_t,
                    neg_v_p, D2, neg_two_sigma2, W_c_t, W_out_t, b_out, toks[b], lps[b])
        steps[b] = k
        total, low = 0.0, np.inf
        for t in range(k):
            lp = np.float64(lps[b, t])
            total += lp
            low = min(low, np.exp(lp))
        prob[b], min_prob[b] = np.exp(total), low
    return toks, steps, lps, prob, min_prob


class CompiledGreedy:
    """:func:`greedy_many` on the weight arrays of a :class:`~kitti_lang.language.model.GreedyOne` (read
    once, here: build a new one after the model changes). GreedyOne's encoder runs both directions in
    one fused pass (gate blocks of n = dirs x h units, each direction's units reading only their own
    direction's state and input weights); the kernel runs each direction on its own, so its weights are
    the fused matrices' blocks of that direction (every other entry of them is zero, checked here: the
    sums are the same, less the zero terms)."""

    def __init__(self, one):
        f32 = lambda a: np.ascontiguousarray(a, dtype=np.float32)  # noqa: E731
        L, H, n, h, dirs = one.L, one.H, one.n, one.enc_h, one.dirs
        # the fused layout's columns of direction d's units, gate by gate (i, f, o, g)
        cols = [np.concatenate([np.arange(k * n + d * h, k * n + (d + 1) * h) for k in range(4)]) for d in range(dirs)]
        tabs, _, _ = one.enc_layers[0]
        recs = [[rec[d * h : (d + 1) * h][:, cols[d]] for d in range(dirs)] for _, _, rec in one.enc_layers]
        wins = [[w[:, 4 * n * d + cols[d]] for d in range(dirs)] for w, _, _ in one.enc_layers[1:]]
        bins = [[b[cols[d]] for d in range(dirs)] for _, b, _ in one.enc_layers[1:]]
        kept = sum(int(np.count_nonzero(a)) for a in [t[:, cols[d]] for d, t in enumerate(tabs)]
                   + [r for rr in recs for r in rr] + [w for ww in wins for w in ww] + [b for bb in bins for b in bb])
        total = (sum(int(np.count_nonzero(t)) for t in tabs[:dirs]) + sum(int(np.count_nonzero(r)) for _, _, r in one.enc_layers)
                 + sum(int(np.count_nonzero(w)) + int(np.count_nonzero(b)) for w, b, _ in one.enc_layers[1:]))
        if kept != total:
            raise ModelError("GreedyOne's fused encoder weights are not block diagonal by direction: the compiled "
                             "decoder cannot run its directions apart")
        self.args = (
            f32([t[:, cols[d]] for d, t in enumerate(tabs[:dirs])]), f32(recs),
            f32(wins if wins else np.zeros((0, dirs, n, 4 * h))), f32(bins if bins else np.zeros((0, dirs, 4 * h))),
            bool(one.feed), f32(one.tgt_table), f32(one.dec_layers[0][0]),
            f32(np.stack([w for w, _ in one.dec_layers[1:]]) if L > 1 else np.zeros((0, 2 * H, 4 * H))),
            f32(np.stack([b for _, b in one.dec_layers[1:]]) if L > 1 else np.zeros((0, 4 * H))),
            f32(one.W_a), MODES[one.mode], f32(one.W_p_t), f32(one.neg_v_p), np.float32(one.D2),
            np.float32(one.neg_two_sigma2), f32(one.W_c_t), f32(one.W_out_t), f32(one.b_out))

    def __call__(self, sources: list[list[int]], max_len: int):
        """Sources (lists of ids, each at least one) -> :func:`greedy_many`'s (toks, steps, lps, prob, min_prob)."""
        ids = np.array([i for s in sources for i in s], dtype=np.int64)
        lens = np.array([len(s) for s in sources], dtype=np.int64)
        return greedy_many(ids, lens, max_len, *self.args)
