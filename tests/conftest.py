"""Shared fixtures. Real KITTI test data lives in ../shared/kitti beside the repository (as in CI)."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED_KITTI = REPO.parent / "shared" / "kitti"
SCANS_ROOT = SHARED_KITTI / "scans"


@pytest.fixture(autouse=True, scope="session")
def _isolated_cache(tmp_path_factory):
    """Tests never touch the user's cache unless KITTI_LANG_TEST_CACHE says where to put it
    (CI sets nothing: a fresh cache per run)."""
    cache = os.environ.get("KITTI_LANG_TEST_CACHE") or str(tmp_path_factory.mktemp("cache"))
    old = os.environ.get("KITTI_LANG_CACHE")
    os.environ["KITTI_LANG_CACHE"] = cache
    os.environ.pop("KITTI_ROOT", None)
    # built-in worlds: clean. The tests were written on the clean worlds (the twins' default is kitti since
    # sequences.yaml twin_profile; tests of that default clear this with monkeypatch.delenv)
    os.environ["KITTI_LANG_PROFILE"] = "clean"
    yield Path(cache)
    if old is None:
        os.environ.pop("KITTI_LANG_CACHE", None)
    else:
        os.environ["KITTI_LANG_CACHE"] = old


@pytest.fixture(scope="session")
def real_root() -> Path:
    if not (SCANS_ROOT / "sequences" / "00" / "velodyne").is_dir():
        pytest.fail(f"real KITTI test data not found at {SCANS_ROOT} (expected ../shared/kitti beside the repo)")
    return SCANS_ROOT


@pytest.fixture
def full_root(tmp_path, real_root) -> Path:
    """A complete KITTI-layout root (scans, labels, calib, times, ground-truth poses) in tmp_path."""
    seq = tmp_path / "sequences" / "00"
    shutil.copytree(real_root / "sequences" / "00", seq)
    shutil.copy(SHARED_KITTI / "sequences" / "00" / "calib.txt", seq / "calib.txt")
    shutil.copy(SHARED_KITTI / "sequences" / "00" / "times.txt", seq / "times.txt")
    (tmp_path / "poses").mkdir()
    shutil.copy(SHARED_KITTI / "poses" / "00.txt", tmp_path / "poses" / "00.txt")
    return tmp_path


@pytest.fixture(scope="session")
def small_town_root(tmp_path_factory) -> Path:
    """A small procedural town (200 m, seed 11) with scans every 10th frame, built once per test run."""
    from kitti_lang.synth.build import build_town
    from kitti_lang.synth.town import TownSettings

    root = tmp_path_factory.mktemp("small-town")
    build_town("small", root, TownSettings(seed=11, size_m=200), slice(0, None, 10), workers=2)
    return root


@pytest.fixture
def sharp_seq2seq():
    """A factory of small NLE models with random weights scaled up (sharp but arbitrary outputs), for checking
    one decoder against another on every wiring: ``sharp_seq2seq(attention, layers, bidirectional, feeding, seed)``."""
    import torch

    from kitti_lang.language.model import NLEModelConfig, Seq2Seq

    def make(attention: str, layers: int, bidirectional: bool, feeding: bool, seed: int):
        torch.manual_seed(seed)
        cfg = NLEModelConfig(embedding_dim=24, hidden_size=32, num_layers=layers, attention=attention, window=3,
                             bidirectional_encoder=bidirectional, input_feeding=feeding)
        m = Seq2Seq(cfg, 50).eval()
        for p in m.parameters():
            p.data.mul_(3.0)
        return m

    return make
