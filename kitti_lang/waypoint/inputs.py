"""BEV arrays -> network input tensors, with the shape checks every entry point shares.

- ``semantic``: an (H, W) uint8 channel-index image (``MapDB.bev``), or its (9, H, W) one-hot stack
  (``bev.project``) -> (B, 9, H, W) float one-hot.
- ``occupancy`` (Baseline 1): the (2, H, W) ``[free, occupied]`` masks of ``MapDB.occupancy``, or the
  compact (H, W) code image the datasets store (0 not observed, 1 free, 2 occupied) -> (B, 2, H, W).
"""

from __future__ import annotations

import numpy as np

from kitti_lang.data.labels import BEV_CHANNELS
from kitti_lang.errors import KittiLangError

N_SEMANTIC = len(BEV_CHANNELS)


class InputError(KittiLangError):
    """A BEV given to a waypoint network has the wrong shape, dtype or values."""


def occupancy_code(occ: np.ndarray) -> np.ndarray:
    """(…, 2, H, W) [free, occupied] masks -> (…, H, W) uint8 code (0 not observed, 1 free, 2 occupied)."""
    occ = np.asarray(occ)
    return (occ[..., 0, :, :] > 0).astype(np.uint8) + 2 * (occ[..., 1, :, :] > 0).astype(np.uint8)


def as_index_batch(bev, kind: str, shape: tuple[int, int], batch: bool = False) -> np.ndarray:
    """Validate one BEV (``batch=False``) or a batch with a leading B axis (``batch=True``) and return
    (B, H, W) uint8 indices (semantic channel or occupancy code).

    One BEV: semantic (H, W) or (9, H, W); occupancy (2, H, W) masks or (H, W) code. A batch: the same with a
    leading B axis."""
    a = np.asarray(bev)
    H, W = shape
    lead = 1 if batch else 0
    what = "a batch of " if batch else ""
    if kind == "semantic":
        if a.ndim == 3 + lead and a.shape[lead] == N_SEMANTIC and a.shape[-2:] == (H, W):
            a = np.argmax(a, axis=lead).astype(np.uint8)
        if a.ndim != 2 + lead or a.shape[-2:] != (H, W):
            lead_s = "B, " if batch else ""
            raise InputError(f"Expected {what}semantic BEV with shape ({lead_s}{H}, {W}) (channel indices) or "
                             f"({lead_s}{N_SEMANTIC}, {H}, {W}) (one-hot); got array of shape {np.asarray(bev).shape}")
        if not np.issubdtype(a.dtype, np.integer):
            raise InputError(f"Expected semantic BEV of integer channel indices (uint8), got dtype {a.dtype}")
        if a.size and (a.min() < 0 or a.max() >= N_SEMANTIC):
            raise InputError(f"semantic BEV values must be channel indices 0..{N_SEMANTIC - 1}, got {a.min()}..{a.max()}")
        return (a if batch else a[None]).astype(np.uint8, copy=False)
    if a.ndim == 3 + lead and a.shape[lead] == 2 and a.shape[-2:] == (H, W):
        a = occupancy_code(a)
    if a.ndim != 2 + lead or a.shape[-2:] != (H, W):
        lead_s = "B, " if batch else ""
        raise InputError(f"Expected {what}occupancy BEV with shape ({lead_s}2, {H}, {W}) ([free, occupied] masks) or "
                         f"({lead_s}{H}, {W}) (code 0/1/2); got array of shape {np.asarray(bev).shape}")
    if a.size and (a.min() < 0 or a.max() > 2):
        raise InputError(f"occupancy code values must be 0 (unseen), 1 (free) or 2 (occupied), got {a.min()}..{a.max()}")
    return (a if batch else a[None]).astype(np.uint8, copy=False)


def pooled(index_batch: np.ndarray, kind: str, factor: int) -> np.ndarray:
    """(B, H, W) uint8 indices -> (B, C, H/f, W/f) float32: the one-hot masks average-pooled by ``factor``
    (exactly ``AvgPool2d(factor)`` of :func:`to_tensor`'s output, computed in numpy: the fast path every
    network call takes, training and inference)."""
    B, H, W = index_batch.shape
    f = factor
    n_codes = N_SEMANTIC if kind == "semantic" else 3
    if f > 1 and H % f == 0 and W % f == 0 and index_batch.size and int(index_batch.max()) < n_codes \
            and int(index_batch.min()) >= 0:
        return _pooled_counts(index_batch, kind, f)
    if kind == "semantic":
        eye = np.eye(N_SEMANTIC, dtype=np.uint8)
    else:
        eye = np.array([[0, 0], [1, 0], [0, 1]], dtype=np.uint8)
    oh = eye[index_batch]  # (B, H, W, C)
    if f > 1:
        oh = oh.reshape(B, H // f, f, W // f, f, -1).sum((2, 4), dtype=np.uint8)
    return np.ascontiguousarray(oh.transpose(0, 3, 1, 2), dtype=np.float32) * np.float32(1.0 / (f * f))


_CELL_CACHE: dict[tuple[int, int, int], np.ndarray] = {}


def _pooled_counts(index_batch: np.ndarray, kind: str, f: int) -> np.ndarray:
    """:func:`pooled` by counting: per (BEV, channel, pooled cell) the cells of that channel (``np.bincount``),
    times ``1 / f**2`` in float32, the same numbers as summing the one-hot masks (small integers, exact), without
    building the (B, H, W, C) one-hot array."""
    B, H, W = index_batch.shape
    h, w = H // f, W // f
    cell = _CELL_CACHE.get((H, W, f))
    if cell is None:  # pooled cell of every fine cell, row-major
        cell = _CELL_CACHE[(H, W, f)] = ((np.arange(H) // f)[:, None] * w + (np.arange(W) // f)[None]).astype(np.intp)
    C = N_SEMANTIC if kind == "semantic" else 2
    hw = h * w
    idx = index_batch.astype(np.intp)
    if kind == "semantic":
        flat = idx * hw
        flat += cell
        flat += (np.arange(B, dtype=np.intp) * (C * hw))[:, None, None]
        flat = flat.ravel()
    else:  # code 0 (not observed) counts in no channel; 1 free -> channel 0, 2 occupied -> channel 1
        seen = idx > 0
        flat = ((idx - 1) * hw + cell + (np.arange(B, dtype=np.intp) * (C * hw))[:, None, None])[seen]
    counts = np.bincount(flat, minlength=B * C * hw)
    return counts.reshape(B, C, h, w).astype(np.float32) * np.float32(1.0 / (f * f))


def to_tensor(index_batch: np.ndarray, kind: str):
    """(B, H, W) uint8 indices -> (B, C, H, W) float32 torch tensor (C = 9 semantic, 2 occupancy)."""
    import torch

    t = torch.from_numpy(np.ascontiguousarray(index_batch)).long()
    if kind == "semantic":
        return torch.nn.functional.one_hot(t, N_SEMANTIC).permute(0, 3, 1, 2).float()
    return torch.stack([t == 1, t == 2], 1).float()
