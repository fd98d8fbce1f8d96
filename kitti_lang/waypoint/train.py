"""Training of the three networks on :class:`~kitti_lang.waypoint.dataset.WgnData` (CPU, torch).

- CNN-D: each batch of BEVs is encoded once and decoded for all 8 tokens; loss = Gaussian NLL (eqs. 2, 5)
  over the tokens whose label is defined + ``mse_weight`` x squared error + ``aux_weight`` x scene loss.
- ED / ED-nosem: loss = weighted cross-entropy of the goal map (eq. 1) + ``aux_weight`` x scene loss; the
  target map has a disc at the goal of every option the pose offers.

A share ``val_fraction`` of the base poses is held out for the per-epoch validation line (the real
validation is on other worlds: :mod:`kitti_lang.waypoint.evaluate`). Seeds: ``train.seed`` fixes the
initialisation, the split and the batch order.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from kitti_lang.waypoint import goalmap
from kitti_lang.waypoint.dataset import WgnData
from kitti_lang.waypoint.inputs import pooled
from kitti_lang.waypoint.settings import WgnSettings


@dataclass
class TrainResult:
    net: object
    history: list[dict] = field(default_factory=list)
    seconds: float = 0.0
    n_train: int = 0
    n_val: int = 0


def split(data: WgnData, fraction: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Train / val sample indices, split by base pose."""
    rng = np.random.default_rng(seed)
    bases = np.unique(data.base)
    val_b = set(rng.choice(bases, size=int(round(fraction * len(bases))), replace=False).tolist()) if fraction > 0 else set()
    is_val = np.array([b in val_b for b in data.base])
    return np.flatnonzero(~is_val), np.flatnonzero(is_val)


class _Batcher:
    def __init__(self, settings: WgnSettings, spec):
        import torch

        self.torch = torch
        self.m = settings.model
        self.scale = self.m.waypoint_scale_m
        self.centres = goalmap.cell_centres(spec, self.m.downsample * self.m.stem_stride) if self.m.architecture == "ed" else None
        self._pooled: dict[int, np.ndarray] = {}

    def inputs(self, data: WgnData) -> np.ndarray:
        """(N, C, h, w) uint8 pooled counts of a whole dataset, computed once (pooled() x f^2)."""
        key = id(data)
        if key not in self._pooled:
            img = data.bev if self.m.input == "semantic" else data.occ
            f = self.m.downsample
            parts = [np.rint(pooled(img[k:k + 256], self.m.input, f) * (f * f)).astype(np.uint8)
                     for k in range(0, len(img), 256)]
            self._pooled[key] = np.concatenate(parts) if parts else np.zeros((0,), np.uint8)
        return self._pooled[key]

    def __call__(self, data: WgnData, idx: np.ndarray) -> dict:
        torch = self.torch
        f = self.m.downsample
        x = self.inputs(data)[idx].astype(np.float32) * np.float32(1.0 / (f * f))
        out = {"x": torch.from_numpy(x), "scene": torch.from_numpy(data.scene[idx])}
        if self.m.architecture == "cnn-d":
            out["wp"] = torch.from_numpy(data.wp[idx] / self.scale)
            out["mask"] = torch.from_numpy(data.wp_valid[idx])
        else:
            out["goal"] = torch.from_numpy(goalmap.targets(data.goals[idx], data.goals_valid[idx], self.centres,
                                                           self.m.goal_radius_m))
        return out


def augment(x, kind: str, spec, factor: int, settings, gen):
    """Train-time corruption of pooled BEVs (B, C, h, w), in place, mimicking partial maps: cells set to
    "not observed" with a per-BEV rate ~ U(0, drop_max) growing with range, and with ``occlude_p`` one
    rectangle of 3-12 m a side at least 6 m from the ego. Not observed = ``unlabelled`` (semantic) or neither
    free nor occupied (occupancy)."""
    import torch

    B, C, h, w = x.shape
    er, ec = spec.ego_row / factor, spec.ego_col / factor
    rr = torch.arange(h, dtype=x.dtype).view(h, 1) - er
    cc = torch.arange(w, dtype=x.dtype).view(1, w) - ec
    rng = torch.sqrt(rr ** 2 + cc ** 2) / math.hypot(max(er, h - er), max(ec, w - ec))
    rate = torch.rand(B, 1, 1, generator=gen) * settings.drop_max
    mask = torch.rand(B, h, w, generator=gen) < rate * rng
    cell_m = spec.resolution * factor
    for b in range(B):
        if float(torch.rand(1, generator=gen)) >= settings.occlude_p:
            continue
        sz = (3.0 + 9.0 * torch.rand(2, generator=gen)) / cell_m
        for _ in range(10):
            r0 = float(torch.rand(1, generator=gen)) * h
            c0 = float(torch.rand(1, generator=gen)) * w
            if math.hypot(r0 - er, c0 - ec) * cell_m >= 6.0:
                break
        mask[b, int(max(0, r0 - sz[0] / 2)):int(r0 + sz[0] / 2) + 1, int(max(0, c0 - sz[1] / 2)):int(c0 + sz[1] / 2) + 1] = True
    m = mask[:, None].to(x.dtype)
    x.mul_(1.0 - m)
    if kind == "semantic":
        x[:, 0:1].add_(m)
    return x


def _loss(net, b: dict, settings: WgnSettings, torch) -> tuple:
    from kitti_lang.waypoint.losses import gaussian_nll, goal_map_loss, masked_mse, scene_loss

    m, t = settings.model, settings.train
    if m.architecture == "cnn-d":
        B = b["x"].shape[0]
        tokens = torch.arange(8).expand(B, 8)
        mu, sigma, scene = net(b["x"], tokens, pooled=True)
        main = gaussian_nll(mu, sigma, b["wp"], b["mask"]) + t.mse_weight * masked_mse(mu, b["wp"], b["mask"])
        err = ((mu.detach() - b["wp"]).norm(dim=-1) * m.waypoint_scale_m)[b["mask"]]
        extra = {"err_m": float(err.mean()) if len(err) else 0.0}
    else:
        logits, scene = net(b["x"], pooled=True)
        main = goal_map_loss(logits, b["goal"], m.goal_weight)
        extra = {}
    aux = scene_loss(scene, b["scene"], m.waypoint_scale_m)
    return main + t.aux_weight * aux, main.item(), aux.item(), extra


def train_net(settings: WgnSettings, data: WgnData, spec, *, net=None, epochs: int | None = None,
              lr: float | None = None, mix: WgnData | None = None, mix_share: float = 0.0, progress=None,
              log=None) -> TrainResult:
    """Train (or continue training ``net``) on ``data``; with ``mix``, each batch draws ``mix_share`` of its
    BEVs from ``mix`` (fine-tuning keeps the base data in view). ``progress(done, total, what)``,
    ``log(line)`` are optional callbacks."""
    import torch

    from kitti_lang.waypoint.nets import build

    t, m = settings.train, settings.model
    torch.manual_seed(t.seed)
    torch.set_num_threads(t.threads)
    rng = np.random.default_rng(t.seed)
    if net is None:
        net = build(m, spec.shape)
    epochs = epochs or t.epochs
    lr = lr or t.lr
    tr, va = split(data, t.val_fraction, t.seed)
    batcher = _Batcher(settings, spec)
    gen = torch.Generator().manual_seed(t.seed)
    factor = m.downsample
    n_mix = int(round(t.batch_size * mix_share)) if mix is not None and len(mix) else 0
    per = t.batch_size - n_mix
    steps_per_epoch = max(1, math.ceil(len(tr) / per))
    total = steps_per_epoch * epochs
    opt = torch.optim.AdamW(net.parameters(), lr=lr, weight_decay=t.weight_decay)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=lr, total_steps=total, pct_start=0.15)
    hist, t0, step = [], time.time(), 0
    for ep in range(epochs):
        net.train()
        order = rng.permutation(tr)
        sums = np.zeros(3)
        for k in range(steps_per_epoch):
            idx = order[k * per:(k + 1) * per]
            if len(idx) < 2:
                continue
            b = batcher(data, idx)
            if n_mix:
                bm = batcher(mix, rng.choice(len(mix), n_mix, replace=False))
                b = {key: torch.cat([b[key], bm[key]]) for key in b}
            if t.augment:
                augment(b["x"], m.input, spec, factor, t, gen)
            loss, main, aux, _ = _loss(net, b, settings, torch)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(net.parameters(), 5.0)
            opt.step()
            sched.step()
            sums += (loss.item(), main, aux)
            step += 1
            if progress is not None:
                progress(step, total, f"training {m.name}")
        row = {"epoch": ep + 1, "loss": round(sums[0] / steps_per_epoch, 4), "main": round(sums[1] / steps_per_epoch, 4),
               "aux": round(sums[2] / steps_per_epoch, 4), "seconds": round(time.time() - t0, 1)}
        if len(va):
            row.update({f"val_{k}": v for k, v in evaluate_loss(net, data, va, settings, spec, batcher=batcher).items()})
        hist.append(row)
        if log is not None:
            log(" ".join(f"{k} {v}" for k, v in row.items()))
    net.eval()
    return TrainResult(net, hist, time.time() - t0, len(tr), len(va))


def evaluate_loss(net, data: WgnData, idx: np.ndarray, settings: WgnSettings, spec, batch: int = 64,
                  batcher=None) -> dict:
    import torch

    batcher = batcher or _Batcher(settings, spec)
    net.eval()
    tot, n, errs = np.zeros(3), 0, []
    with torch.no_grad():
        for k in range(0, len(idx), batch):
            b = batcher(data, idx[k:k + batch])
            loss, main, aux, extra = _loss(net, b, settings, torch)
            w = len(idx[k:k + batch])
            tot += np.array([loss.item(), main, aux]) * w
            n += w
            if "err_m" in extra:
                errs.append(extra["err_m"] * w)
    out = {"loss": round(tot[0] / n, 4), "main": round(tot[1] / n, 4), "aux": round(tot[2] / n, 4)}
    if errs:
        out["err_m"] = round(sum(errs) / n, 3)
    return out
