"""Dataset sampling, training, checkpoints and the predictor on a small rendered toy town."""

from __future__ import annotations

import json

import numpy as np
import pytest

from kitti_lang.bev import BevSpec
from kitti_lang.errors import ModelError
from kitti_lang.waypoint import checkpoint
from kitti_lang.waypoint.dataset import WgnData, cached_world_data, sample_world
from kitti_lang.waypoint.evaluate import judge_dataset
from kitti_lang.waypoint.predictor import Prediction, SceneInfo, WaypointPredictor
from kitti_lang.language.tokens import TOKENS
from kitti_lang.waypoint.settings import LabelSettings, SamplingSettings, preset
from tests.fixtures.toy_town import toy_world
from kitti_lang.waypoint.train import train_net

SPEC = BevSpec()


@pytest.fixture(scope="module")
def world():
    return toy_world(seed=7, nx=3, ny=3, block_m=55.0)


@pytest.fixture(scope="module")
def data(world):
    return sample_world(world, 160, SamplingSettings(poses=160), LabelSettings(), SPEC, seed=0)


def _quick(name: str, epochs: int = 2):
    s = preset(name)
    return s.model_copy(update={"train": s.train.model_copy(update={"epochs": epochs, "val_fraction": 0.1})})


def test_sampling_labels_every_token_and_junction_share(data):
    assert len(data) == 160 and data.bev.shape == (160, 128, 128) and data.occ.shape == (160, 128, 128)
    assert set(np.unique(data.occ)) <= {0, 1, 2}
    assert data.wp_valid.mean() > 0.8  # only straight-at-a-stem is undefined
    near = data.scene[:, 0] > 0
    assert 0.3 < near.mean() < 0.9
    assert np.abs(np.degrees(data.dyaw)).max() <= 75.0 + 1e-6
    # the labels are the judge's own ground truth: judged against themselves they are all correct
    rec = judge_dataset(data, data.wp, {data.worlds[0]: world_graph(data)}, SPEC)
    assert rec.correct.all() and len(rec) == int(data.wp_valid.sum())


def world_graph(data):
    return _WORLD_GRAPHS[data.worlds[0]]


_WORLD_GRAPHS: dict = {}


@pytest.fixture(autouse=True, scope="module")
def _graphs(world):
    _WORLD_GRAPHS[world.name] = world.graph


def test_dataset_cache_round_trip(world):
    st = SamplingSettings(poses=12)
    d1, k1 = cached_world_data(world, 12, st, LabelSettings(), SPEC, seed=3)
    d2, k2 = cached_world_data(world, 12, st, LabelSettings(), SPEC, seed=3)
    assert k1 == k2 and "cache" in d2.meta
    assert np.array_equal(d1.bev, d2.bev) and np.allclose(d1.wp, d2.wp)
    _, k3 = cached_world_data(world, 12, st, LabelSettings(), SPEC, seed=4)
    assert k3 != k1
    both = WgnData.concat([d1, d2])
    assert len(both) == 24 and both.worlds == [world.name] and both.base.max() == 23


def test_cnn_d_trains_saves_loads_and_predicts(data, tmp_path):
    s = _quick("cnn-d", epochs=3)
    res = train_net(s, data, SPEC)
    h = res.history
    assert len(h) == 3 and h[-1]["loss"] < h[0]["loss"]
    rec = {"model": "cnn-d", "data": [{"world": data.worlds[0], "samples": len(data)}], "history": h}
    path = checkpoint.save(tmp_path / "ck", res.net, s, SPEC, rec)
    assert json.loads((path / "record.json").read_text())["history"] == json.loads(json.dumps(h))
    wgn = WaypointPredictor.load(path=path)
    assert wgn.name == "cnn-d" and wgn.input_kind == "semantic"
    one = wgn.predict(data.bev[0], "L")
    assert isinstance(one, Prediction) and one.waypoint_ego.shape == (2,) and one.sigma.shape == (2,)
    assert isinstance(one.scene, SceneInfo) and 0 <= one.scene.junction_ahead <= 1
    batch = wgn.predict_batch(data.bev[:3], ["L", "R", "TNL"])
    assert np.allclose(batch[0].waypoint_ego, one.waypoint_ego, atol=1e-4)
    toks = wgn.predict_tokens(data.bev[0], TOKENS)
    assert np.allclose(toks[0].waypoint_ego, one.waypoint_ego, atol=1e-4)
    grid = wgn.predict_grid(data.bev[:3])
    assert grid["waypoint"].shape == (3, 8, 2)
    assert np.allclose(grid["waypoint"][1, TOKENS.index("R")], batch[1].waypoint_ego, atol=1e-4)
    with pytest.raises(Exception, match="unknown behaviour token 'LEFT'"):
        wgn.predict(data.bev[0], "LEFT")


def test_encoder_decoder_baselines_train_and_pick_goals(data):
    for name, kind in (("ed", "semantic"), ("ed-nosem", "occupancy")):
        s = _quick(name, epochs=1)
        res = train_net(s, data, SPEC)
        wgn = WaypointPredictor(res.net, s, SPEC)
        assert wgn.input_kind == kind
        img = data.bev[:2] if kind == "semantic" else data.occ[:2]
        p = wgn.predict_batch(img, ["L", "NR"])
        assert p[0].candidates.ndim == 2 and p[0].candidates.shape[1] == 2
        assert any(np.allclose(p[0].waypoint_ego, c) for c in p[0].candidates)


def test_missing_or_broken_checkpoint_is_a_model_error(tmp_path):
    with pytest.raises(ModelError, match="missing model.pt, config.json, record.json"):
        WaypointPredictor.load(path=tmp_path)
    (tmp_path / "model.pt").write_bytes(b"junk")
    (tmp_path / "config.json").write_text("{}")
    (tmp_path / "record.json").write_text("{}")
    with pytest.raises(ModelError, match="config.json: does not fit"):
        WaypointPredictor.load(path=tmp_path)
    with pytest.raises(ModelError, match="unknown waypoint model 'big'"):
        WaypointPredictor.load("big")
