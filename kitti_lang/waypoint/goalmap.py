"""The encoder-decoder baselines' goal map (numpy): training targets from goal points, goal extraction
from a predicted map, and the token-based choice of one goal (the paper's "post-processing module").

The map has one cell per ``factor`` x ``factor`` BEV cells (``factor = downsample * stem_stride``); map cell
``(i, j)`` is centred on the centre of that block of BEV cells.

Choosing a goal for a token (:func:`select_goal`): each candidate's bearing ``atan2(y, x)`` in the ego frame;
the *reference* is the candidate nearest straight ahead. ``L``/``TL`` take the leftmost candidate when it is
more than ``turn_deg`` left of the reference, ``R``/``TR`` the rightmost likewise, else the reference;
``N*`` tokens take the reference; a signal token at a junction where the scene head sees no light
(``light < 0.5``) takes the reference as well.
"""

from __future__ import annotations

import math

import numpy as np

TURN_DEG = 30.0


def cell_centres(spec, factor: int) -> np.ndarray:
    """(h, w, 2) ego-frame (x, y) of the goal-map cell centres."""
    h, w = spec.rows // factor, spec.cols // factor
    i, j = np.meshgrid(np.arange(h), np.arange(w), indexing="ij")
    rc = np.stack([i * factor + factor / 2.0, j * factor + factor / 2.0], -1)
    return spec.rowcol_to_ego_xy(rc - 0.5)


def targets(goals: np.ndarray, valid: np.ndarray, centres: np.ndarray, radius_m: float) -> np.ndarray:
    """(B, 2, h, w) float32 [goal, background] maps: discs of ``radius_m`` around the valid goals (B, K, 2)."""
    d2 = ((centres[None, None] - goals[:, :, None, None, :]) ** 2).sum(-1)  # (B, K, h, w)
    d2 = np.where(valid[:, :, None, None], d2, np.inf)
    g = (d2.min(1) <= radius_m ** 2).astype(np.float32)
    return np.stack([g, 1.0 - g], 1)


def extract_goals(prob: np.ndarray, centres: np.ndarray, threshold: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """Goal candidates of a goal-probability map (h, w): the probability-weighted centroid of each connected
    region above ``threshold`` (or the single best cell when none is). Returns (K, 2) ego xy and (K,) mass."""
    from scipy import ndimage

    lab, n = ndimage.label(prob >= threshold)
    if n == 0:
        k = np.unravel_index(int(np.argmax(prob)), prob.shape)
        return centres[k][None].astype(np.float64), np.array([float(prob[k])])
    idx = np.arange(1, n + 1)
    mass = ndimage.sum_labels(prob, lab, idx)
    xs = ndimage.sum_labels(prob * centres[..., 0], lab, idx) / mass
    ys = ndimage.sum_labels(prob * centres[..., 1], lab, idx) / mass
    return np.stack([xs, ys], 1), np.asarray(mass, dtype=np.float64)


def select_goal(candidates: np.ndarray, token: str, light_prob: float = 1.0, turn_deg: float = TURN_DEG) -> int:
    """Index of the candidate (K, 2) a token picks (see the module docstring)."""
    bearing = np.degrees(np.arctan2(candidates[:, 1], candidates[:, 0]))
    ref = int(np.argmin(np.abs(bearing)))
    signal = token.startswith("T")
    if "N" in token or (signal and light_prob < 0.5):
        return ref
    if token.endswith("L"):
        k = int(np.argmax(bearing))
        return k if bearing[k] - bearing[ref] > turn_deg else ref
    k = int(np.argmin(bearing))
    return k if bearing[ref] - bearing[k] > turn_deg else ref


def dedupe(points: np.ndarray, valid: np.ndarray, min_sep_m: float = 2.0) -> np.ndarray:
    """valid mask (K,) with points closer than ``min_sep_m`` to an earlier valid point dropped."""
    keep = valid.copy()
    for a in range(len(points)):
        if not keep[a]:
            continue
        for b in range(a + 1, len(points)):
            if keep[b] and math.dist(points[a], points[b]) < min_sep_m:
                keep[b] = False
    return keep
