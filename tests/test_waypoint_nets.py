"""Networks, losses, input encoding and the encoder-decoder's goal post-processing."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from kitti_lang.bev import BevSpec
from kitti_lang.waypoint import goalmap
from kitti_lang.waypoint.inputs import InputError, as_index_batch, occupancy_code, pooled, to_tensor
from kitti_lang.waypoint.losses import gaussian_nll, goal_map_loss, scene_loss
from kitti_lang.waypoint.nets import build
from kitti_lang.waypoint.settings import MODEL_PRESETS, ModelSettings

SPEC = BevSpec()


def test_numpy_pooling_equals_avgpool_of_the_one_hot():
    rng = np.random.default_rng(0)
    idx = rng.integers(0, 9, (3, 128, 128)).astype(np.uint8)
    ref = torch.nn.functional.avg_pool2d(to_tensor(idx, "semantic"), 2).numpy()
    assert np.array_equal(pooled(idx, "semantic", 2), ref)
    occ = rng.integers(0, 3, (2, 128, 128)).astype(np.uint8)
    ref = torch.nn.functional.avg_pool2d(to_tensor(occ, "occupancy"), 2).numpy()
    assert np.array_equal(pooled(occ, "occupancy", 2), ref)


@pytest.mark.parametrize("name", list(MODEL_PRESETS))
def test_network_shapes_and_pooled_path(name):
    s = MODEL_PRESETS[name]
    net = build(s).eval()
    c = 9 if s.input == "semantic" else 2
    x = torch.rand(2, c, 128, 128)
    xp = torch.nn.functional.avg_pool2d(x, 2)
    with torch.no_grad():
        if s.architecture == "cnn-d":
            tok = torch.tensor([[0, 3, 7], [1, 2, 4]])
            mu, sigma, scene = net(x, tok)
            mu2, _, _ = net(xp, tok, pooled=True)
            assert mu.shape == (2, 3, 2) and sigma.shape == (2, 3, 2) and scene.shape == (2, 6)
            assert bool((sigma > 0).all())
            assert torch.allclose(mu, mu2, atol=1e-5)
        else:
            logits, scene = net(x)
            assert logits.shape == (2, 2, 32, 32) and scene.shape == (2, 6)


def test_isotropic_sigma_is_one_value_for_both_axes():
    net = build(ModelSettings(isotropic_sigma=True)).eval()
    with torch.no_grad():
        _, sigma, _ = net(torch.rand(1, 9, 128, 128), torch.tensor([[0, 1]]))
    assert torch.equal(sigma[..., 0], sigma[..., 1])


def test_gaussian_nll_is_eq2():
    mu = torch.tensor([[1.0, 2.0], [0.0, 0.0]])
    sigma = torch.tensor([[0.5, 2.0], [1.0, 1.0]])
    w = torch.tensor([[1.5, 1.0], [3.0, 0.0]])
    mask = torch.tensor([True, False])
    got = gaussian_nll(mu, sigma, w, mask).item()
    z = ((w[0] - mu[0]) / sigma[0]) ** 2
    want = 0.5 * z.sum() + torch.log(sigma[0]).sum() + math.log(2 * math.pi)
    assert got == pytest.approx(want.item(), rel=1e-6)


def test_goal_map_loss_weights_goal_pixels_by_alpha():
    logits = torch.zeros(1, 2, 4, 4)
    tgt = torch.zeros(1, 2, 4, 4)
    tgt[0, 0, 1, 1] = 1.0
    tgt[0, 1] = 1.0 - tgt[0, 0]
    l1 = goal_map_loss(logits, tgt, alpha_goal=1.0).item()
    l20 = goal_map_loss(logits, tgt, alpha_goal=20.0).item()
    assert l1 == pytest.approx(math.log(2), rel=1e-6)  # every pixel: -log(0.5)
    assert l20 == pytest.approx(math.log(2) * (1 + 19 / 32), rel=1e-6)  # 1 of 32 class-pixels weighted 20


def test_scene_loss_ignores_distance_without_junction():
    out = torch.zeros(2, 6)
    lab = torch.tensor([[0.0, 0, 0, 1, 0, 0], [0.0, 0, 0, 1, 0, 0]])
    lab2 = lab.clone()
    lab2[:, 1] = 50.0
    assert scene_loss(out, lab, 10.0).item() == pytest.approx(scene_loss(out, lab2, 10.0).item())


def test_goal_targets_extraction_and_token_choice():
    c = goalmap.cell_centres(SPEC, 4)
    assert c.shape == (32, 32, 2)
    goals = np.array([[[12.0, 9.0], [22.0, 0.5], [11.0, -8.0], [0, 0]]])
    valid = np.array([[True, True, True, False]])
    t = goalmap.targets(goals, valid, c, 1.5)
    assert t.shape == (1, 2, 32, 32) and np.allclose(t[0, 0] + t[0, 1], 1.0)
    cands, mass = goalmap.extract_goals(t[0, 0], c)
    assert len(cands) == 3
    for g in goals[0, :3]:
        assert np.min(np.linalg.norm(cands - g, axis=1)) < 0.6
    pick = {tok: cands[goalmap.select_goal(cands, tok, light_prob=0.9)] for tok in ("L", "R", "NL", "TR", "TNL")}
    assert pick["L"][1] > 5 and pick["R"][1] < -5 and pick["TR"][1] < -5
    assert abs(pick["NL"][1]) < 1 and abs(pick["TNL"][1]) < 1
    dark = cands[goalmap.select_goal(cands, "TL", light_prob=0.1)]
    assert abs(dark[1]) < 1  # no light seen: a signal token goes straight
    one = np.array([[20.0, 0.0]])
    assert goalmap.select_goal(one, "L") == 0  # nothing to the left: straight


def test_input_errors_name_the_shape():
    with pytest.raises(InputError, match=r"Expected semantic BEV with shape \(128, 128\).*got array of shape \(64, 64\)"):
        as_index_batch(np.zeros((64, 64), np.uint8), "semantic", (128, 128))
    with pytest.raises(InputError, match="channel indices 0..8, got 12..12"):
        as_index_batch(np.full((128, 128), 12, np.uint8), "semantic", (128, 128))
    with pytest.raises(InputError, match="integer channel indices"):
        as_index_batch(np.zeros((128, 128), np.float32), "semantic", (128, 128))
    with pytest.raises(InputError, match=r"Expected occupancy BEV with shape \(2, 128, 128\)"):
        as_index_batch(np.zeros((3, 128, 128, 5), np.uint8), "occupancy", (128, 128))
    with pytest.raises(InputError, match=r"Expected a batch of semantic BEV with shape \(B, 128, 128\)"):
        as_index_batch(np.zeros((128, 128), np.uint8), "semantic", (128, 128), batch=True)
    two_codes = np.full((2, 128, 128), 2, np.uint8)
    assert as_index_batch(two_codes, "occupancy", (128, 128), batch=True).shape == (2, 128, 128)
    oh = np.zeros((9, 128, 128), np.uint8)
    oh[2] = 1
    assert (as_index_batch(oh, "semantic", (128, 128)) == 2).all()  # a one-hot stack is accepted
    occ = np.zeros((2, 128, 128), np.uint8)
    occ[1, :5] = 1
    occ[0, 5:10] = 1
    code = occupancy_code(occ)
    assert (code[:5] == 2).all() and (code[5:10] == 1).all() and (code[10:] == 0).all()


@pytest.mark.parametrize("name", list(MODEL_PRESETS))
@pytest.mark.parametrize("coords", [False, True])
def test_functional_inference_is_the_modules_forward_bit_for_bit(name, coords):
    """nets.encode_eval / head_eval / scene_eval / ed_eval (the replay's single-BEV path without module dispatch)
    give exactly the modules' numbers, for trained-like weights (random, with running statistics) in eval mode;
    in train mode or with a hook they are not used (eval_ready False)."""
    from kitti_lang.waypoint import nets

    torch.manual_seed(0)
    m = MODEL_PRESETS[name].model_copy(update={"coords": coords, "dropout": 0.1 if name == "cnn-d" else 0.0})
    net = build(m, SPEC.shape)
    for mod in net.modules():  # running statistics far from the defaults
        if isinstance(mod, torch.nn.BatchNorm2d):
            mod.running_mean.uniform_(-0.5, 0.5)
            mod.running_var.uniform_(0.5, 2.0)
    net.eval()
    assert nets.eval_ready(net)
    rng = np.random.default_rng(1)
    kind = "semantic" if m.input == "semantic" else "occupancy"
    for _ in range(4):
        idx = rng.integers(0, 9 if kind == "semantic" else 3, (1, *SPEC.shape)).astype(np.uint8)
        x = torch.from_numpy(pooled(idx, kind, m.downsample))
        with torch.inference_mode():
            fast = nets.compile_eval(net)
            if m.architecture == "cnn-d":
                f = net.encode(x, pooled=True)
                assert torch.equal(nets.encode_eval(net, x), f) and torch.equal(fast.encode(x), f)
                tok = torch.tensor([[0, 3, 5, 7]])
                for a, b, c in zip(nets.head_eval(net, f, tok), fast.head(f, tok), net.head(f, tok)):
                    assert torch.equal(a, c) and torch.equal(b, c)
                assert torch.equal(nets.scene_eval(net, f), net.scene(f)) and torch.equal(fast.scene(f), net.scene(f))
            else:
                for a, b, c in zip(nets.ed_eval(net, x), fast.ed(x), net(x, pooled=True)):
                    assert torch.equal(a, c) and torch.equal(b, c)
    net.train()
    assert not nets.eval_ready(net) and nets.compile_eval(net) is None
    net.eval()
    h = net.encoder.stem.register_forward_hook(lambda *a: None)
    assert not nets.eval_ready(net)
    h.remove()
    assert nets.eval_ready(net)
