"""Polyline helpers of the road graph and its labels: (M, 2) arrays of world xy, lengths in metres.

One point-to-polyline projection (:func:`nearest_on_polyline`) serves the graph builder (splitting a road
where a side street joins it), the twins (snapping nodes onto roads) and the labels (arc positions on a route).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def polyline_length(P: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(P, axis=0), axis=1).sum()) if len(P) > 1 else 0.0


def arc_lengths(P: np.ndarray) -> np.ndarray:
    """(M,) arc length of each vertex from the first."""
    return np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))]


def resample_polyline(P: np.ndarray, step: float) -> np.ndarray:
    """Points every ``step`` metres along a polyline (first and last point kept)."""
    P = np.asarray(P, dtype=np.float64)
    d = np.linalg.norm(np.diff(P, axis=0), axis=1)
    keep = np.r_[True, d > 1e-9]
    P, s = P[keep], np.r_[0.0, np.cumsum(d[d > 1e-9])]
    if len(P) < 2:
        return P.copy()
    n = max(1, int(math.ceil(s[-1] / step)))
    t = np.linspace(0.0, s[-1], n + 1)
    return np.stack([np.interp(t, s, P[:, 0]), np.interp(t, s, P[:, 1])], axis=1)


def polyline_normals(P: np.ndarray) -> np.ndarray:
    """Unit left normals (N, 2) of a polyline (central differences)."""
    t = np.gradient(P, axis=0)
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-12)
    return np.stack([-t[:, 1], t[:, 0]], axis=1)


def point_at_distance(P: np.ndarray, dist: float) -> tuple[np.ndarray, float]:
    """Point and tangent angle at arc length ``dist`` along P (clamped to its ends)."""
    d = np.linalg.norm(np.diff(P, axis=0), axis=1)
    s = np.r_[0.0, np.cumsum(d)]
    dist = float(np.clip(dist, 0.0, s[-1]))
    i = int(np.clip(np.searchsorted(s, dist, side="right") - 1, 0, len(P) - 2))
    f = (dist - s[i]) / max(d[i], 1e-12)
    p = P[i] + f * (P[i + 1] - P[i])
    v = P[i + 1] - P[i]
    return p, math.atan2(v[1], v[0])


def point_at(P: np.ndarray, s_arr: np.ndarray, s: float) -> np.ndarray:
    """The point at arc ``s`` of P (vertex arcs ``s_arr``, from :func:`arc_lengths`), clamped to its ends."""
    s = float(np.clip(s, s_arr[0], s_arr[-1]))
    return np.array([np.interp(s, s_arr, P[:, 0]), np.interp(s, s_arr, P[:, 1])])


@dataclass(frozen=True)
class Foot:
    """The point of a polyline nearest to a query point: on segment ``segment`` (P[i] -> P[i+1]) at fraction
    ``t``; ``arc`` is its arc length from P[0] (None when the vertex arcs were not given)."""

    segment: int
    t: float
    point: np.ndarray  # (2,)
    distance: float
    arc: float | None


def nearest_on_polyline(P: np.ndarray, q: np.ndarray, s_arr: np.ndarray | None = None,
                        s_max: float | None = None) -> Foot:
    """The point of polyline P (M >= 2, 2) nearest to q (2,). With the vertex arcs ``s_arr`` the foot's arc is
    given, and ``s_max`` keeps only segments starting at arcs <= s_max."""
    a, b = P[:-1], P[1:]
    ab = b - a
    L2 = np.maximum((ab**2).sum(1), 1e-12)
    t = np.clip(((q - a) * ab).sum(1) / L2, 0.0, 1.0)
    foot = a + t[:, None] * ab
    d = np.linalg.norm(foot - q, axis=1)
    if s_max is not None:
        d = np.where(s_arr[:-1] <= s_max, d, np.inf)
    i = int(np.argmin(d))
    arc = float(s_arr[i] + t[i] * np.sqrt(L2[i])) if s_arr is not None else None
    return Foot(i, float(t[i]), foot[i], float(d[i]), arc)


def distance_to(P: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Distance of points q (N, 2) to polyline P (M, 2)."""
    q = np.atleast_2d(q)
    if len(P) == 1:
        return np.linalg.norm(q - P[0], axis=1)
    a, b = P[:-1][None], P[1:][None]
    ab = b - a
    L2 = np.maximum((ab ** 2).sum(-1), 1e-12)
    t = np.clip(((q[:, None] - a) * ab).sum(-1) / L2, 0.0, 1.0)
    foot = a + t[..., None] * ab
    return np.linalg.norm(foot - q[:, None], axis=-1).min(1)
