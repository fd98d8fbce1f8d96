"""The numba-compiled greedy decoder (language/compiled.py) against the numpy one it compiles (the reference),
and the fallback to numpy without numba. Not timed: benchmarks/bench_nle.py measures the speed."""

from __future__ import annotations

import sys

import numpy as np
import pytest
import torch

from kitti_lang.errors import ModelError
from kitti_lang.language.corpus import generate
from kitti_lang.language.encode import NaturalLanguageEncoder
from kitti_lang.language.model import GreedyOne, NLEModelConfig, Seq2Seq
from kitti_lang.language.people import PEOPLE_DEV
from kitti_lang.language.settings import NLETrainConfig

pytest.importorskip("numba")


@pytest.fixture(scope="module")
def encoders():
    numpy_enc = NaturalLanguageEncoder.load(compiled=False)
    return numpy_enc, NaturalLanguageEncoder(numpy_enc.model, numpy_enc.vocab, numpy_enc.meta, compiled=True)


def test_compiled_encoder_equals_the_numpy_one_on_generated_instructions(encoders):
    """encode_many one instruction at a time (as the replay calls it): the same encodings, refusals and
    rule encodings, the confidences to float rounding, on a few hundred generated instructions from the
    shipped checkpoint's corpus (test, held-out templates and constructions, long plans) and the
    hand-written set."""
    numpy_enc, compiled_enc = encoders
    corpus = generate(NLETrainConfig(**numpy_enc.meta["config"]).corpus)
    texts = ([e.text for e in corpus["test"][:150]] + [e.text for e in corpus["heldout"][:80]]
             + [e.text for e in corpus["heldout_constructions"][:80]] + [e.text for e in corpus["long"][:40]]
             + [t for t, _ in PEOPLE_DEV])
    for text in texts:
        [a] = numpy_enc.encode_many([text])
        [b] = compiled_enc.encode_many([text])
        assert (b.encoding, b.error, b.rules_encoding) == (a.encoding, a.error, a.rules_encoding), text
        assert (b.confidence is None) == (a.confidence is None)
        if a.confidence is not None:
            assert b.confidence == pytest.approx(a.confidence, abs=1e-5), text
    assert compiled_enc._one.compiled and not numpy_enc._one.compiled


@pytest.mark.parametrize("attention,layers,bidirectional,feeding", [
    ("local-p", 2, True, False), ("local-p", 1, True, True), ("local-m", 3, False, False), ("global", 2, True, True),
    ("local-m", 1, False, True), ("global", 3, False, False),
])
def test_compiled_decoder_equals_the_numpy_one_for_every_wiring(attention, layers, bidirectional, feeding, sharp_seq2seq):
    """Random weights (scaled up: sharp but arbitrary outputs) for every attention, encoder and decoder
    wiring; several sources side by side, of different lengths: the same tokens and step count, the
    probabilities to float rounding."""
    m = sharp_seq2seq(attention, layers, bidirectional, feeding, seed=7)
    ref, got = GreedyOne(m, compiled=False), GreedyOne(m, compiled=True)
    g = np.random.default_rng(3)
    for _ in range(25):
        sources = [g.integers(2, 50, int(g.integers(1, 30))).tolist() for _ in range(int(g.integers(1, 4)))]
        for a, b in zip(ref.decode_many(sources), got.decode_many(sources)):
            assert b.ids == a.ids, sources
            assert b.prob == pytest.approx(a.prob, abs=1e-5)
            assert b.min_token_prob == pytest.approx(a.min_token_prob, abs=1e-5)
    # an empty source reads as <unk>, as in numpy; max_len caps the steps
    assert got.decode_many([[]])[0].ids == ref.decode_many([[]])[0].ids
    assert [d.ids for d in got.decode_many([[5, 6, 7]], max_len=1)] == [d.ids for d in ref.decode_many([[5, 6, 7]], max_len=1)]


def test_compiled_tanh_is_the_correctly_rounded_one():
    """The kernel's tanh (float64 inside, rounded) equals float64 tanh rounded to float32 on a dense grid
    and the edge cases (signed zeros, tiny and huge arguments)."""
    from kitti_lang.language.compiled import _tanh

    rng = np.random.default_rng(0)
    x = np.concatenate([rng.normal(0, s, 20000) for s in (1e-4, 0.1, 1, 4, 20)] + [np.linspace(-10, 10, 20001)])
    x = np.concatenate([x, [0.0, -0.0, 1e-30, -1e-30, 1e-8, 9.0, 9.2, 50, -50, 3e38, -3e38]]).astype(np.float32)
    got = np.array([_tanh(v) for v in x], dtype=np.float32)
    want = np.tanh(x.astype(np.float64)).astype(np.float32)
    assert np.array_equal(got.view(np.int32), want.view(np.int32))  # bit for bit, the signs of zeros too


@pytest.mark.parametrize("blocked", ["numba", "kitti_lang.language.compiled"])
def test_without_numba_the_numpy_decoder_is_used(monkeypatch, blocked):
    """Where numba does not import, GreedyOne decodes in numpy with no error (compiled=None), and says so;
    compiled=True then raises the ImportError."""
    torch.manual_seed(1)
    m = Seq2Seq(NLEModelConfig(embedding_dim=16, hidden_size=16), 30).eval()
    monkeypatch.delitem(sys.modules, "kitti_lang.language.compiled", raising=False)  # imported afresh ..
    monkeypatch.setitem(sys.modules, blocked, None)  # .. where `import numba` (or the module) -> ImportError
    one = GreedyOne(m)
    assert not one.compiled
    assert one.decode([4, 5, 6]).ids == GreedyOne(m, compiled=False).decode([4, 5, 6]).ids
    with pytest.raises(ImportError):
        GreedyOne(m, compiled=True)


def test_the_kernel_refuses_weights_that_are_not_block_diagonal():
    """The kernel runs the encoder's directions apart, so it checks that GreedyOne's fused weights keep
    them apart (an entry between the directions would be dropped silently otherwise)."""
    from kitti_lang.language.compiled import CompiledGreedy

    torch.manual_seed(2)
    one = GreedyOne(Seq2Seq(NLEModelConfig(embedding_dim=16, hidden_size=16), 30).eval(), compiled=False)
    CompiledGreedy(one)
    tabs, b, rec = one.enc_layers[0]
    rec = rec.copy()
    rec[0, -1] = 1.0  # forward unit 0 feeding a backward gate
    one.enc_layers[0] = (tabs, b, rec)
    with pytest.raises(ModelError, match="block diagonal"):
        CompiledGreedy(one)


def test_the_kernel_cache_goes_to_the_kitti_lang_cache_folder(monkeypatch, tmp_path, encoders):
    """numba's cache: $NUMBA_CACHE_DIR where set, else cache_dir()/numba (never __pycache__ beside the module,
    which an installed package may not be able to write); the compiled kernel's index is there."""
    import os
    from pathlib import Path

    import numba

    from kitti_lang.language import compiled

    _, compiled_enc = encoders
    compiled_enc.encode_many(["take the second left"])
    where = Path(os.environ["NUMBA_CACHE_DIR"])
    assert Path(numba.config.CACHE_DIR) == where
    assert list(where.rglob("*greedy_many*.nbi")), sorted(where.rglob("*"))[:10]
    assert not list((Path(compiled.__file__).parent / "__pycache__").glob("compiled.greedy_many*.nbi"))

    monkeypatch.delenv("NUMBA_CACHE_DIR")
    monkeypatch.setenv("KITTI_LANG_CACHE", str(tmp_path / "c"))
    compiled._use_kitti_lang_cache()
    assert os.environ["NUMBA_CACHE_DIR"] == str(tmp_path / "c" / "numba")
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "mine"))
    compiled._use_kitti_lang_cache()
    assert os.environ["NUMBA_CACHE_DIR"] == str(tmp_path / "mine")


def test_default_encoder_reads_its_first_requests_in_numpy_then_compiles(encoders):
    """compiled=None: the numpy decoder for the first COMPILE_AFTER requests (no numba import for a short
    command), then the compiled one where numba imports; the same encodings throughout."""
    numpy_enc, _ = encoders
    enc = NaturalLanguageEncoder(numpy_enc.model, numpy_enc.vocab, numpy_enc.meta)
    enc.COMPILE_AFTER = 3
    texts = ["take the second left", "turn right at the lights twice", "go past two junctions and turn left",
             "left at the third signal", "right, then left"]
    seen = []
    for t in texts:
        [r] = enc.encode_many([t])
        seen.append(enc._one.compiled)
        assert r.encoding == numpy_enc.encode_many([t])[0].encoding
    assert seen[:2] == [False, False] and seen[-1] is True
