"""Training losses: the Gaussian negative log-likelihood of CNN-D (paper eqs. 2 and 5), the weighted
cross-entropy of the encoder-decoder goal map (eq. 1), and the scene head's loss."""

from __future__ import annotations

import math

import torch
from torch.nn import functional as F


def gaussian_nll(mu, sigma, target, mask):
    """Mean over masked entries of ``-log N(target | mu, diag(sigma^2))`` (eq. 2 with c = 2; eq. 5).

    mu, sigma, target: (..., 2); mask: (...) bool."""
    z = (target - mu) / sigma
    nll = 0.5 * (z ** 2).sum(-1) + torch.log(sigma).sum(-1) + math.log(2 * math.pi)
    m = mask.to(nll.dtype)
    return (nll * m).sum() / m.sum().clamp(min=1.0)


def masked_mse(mu, target, mask):
    m = mask.to(mu.dtype)
    return (((mu - target) ** 2).sum(-1) * m).sum() / m.sum().clamp(min=1.0)


def goal_map_loss(logits, target, alpha_goal: float):
    """Eq. 1: sum over the 2 classes (goal, background) of ``alpha_k [W(-log z_k) + (1 - W)(-log(1 - z_k))]``
    with sigmoid z; W the class's target map. logits, target: (B, 2, H, W); alpha = (alpha_goal, 1)."""
    bce = F.binary_cross_entropy_with_logits(logits, target, reduction="none")
    alpha = torch.tensor([alpha_goal, 1.0], dtype=logits.dtype, device=logits.device).view(1, 2, 1, 1)
    w = torch.where(target > 0.5, alpha, torch.ones_like(alpha))  # the class weight applies to its positives
    return (bce * w).mean()


def scene_loss(out, labels, scale_m: float):
    """out (B, 6) from :class:`SceneHead`; labels (B, 6) = [junction, distance_m, left, straight, right, light].

    Logits: BCE on junction, left/straight/right, light; the distance is smooth-L1 where a junction is ahead."""
    logits = out[:, :5]
    tgt = torch.stack([labels[:, 0], labels[:, 2], labels[:, 3], labels[:, 4], labels[:, 5]], 1)
    bce = F.binary_cross_entropy_with_logits(logits, tgt)
    j = labels[:, 0] > 0.5
    dist = F.smooth_l1_loss(out[j, 5], labels[j, 1] / scale_m) if bool(j.any()) else out[:, 5].sum() * 0.0
    return bce + dist
