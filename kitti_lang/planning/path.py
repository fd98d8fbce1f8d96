"""Path geometry without OMPL: arc length, following a path, dense collision checks."""

from __future__ import annotations

import math

import numpy as np

from kitti_lang.planning.errors import PlanningError


def check_path(path: np.ndarray, name: str = "path") -> np.ndarray:
    """Return ``path`` as float64 (M, 3) x, y, yaw with M >= 1, or raise naming the bad shape."""
    p = np.asarray(path, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3 or len(p) < 1:
        raise PlanningError(f"Expected {name} with shape (M, 3) (x, y, yaw; M >= 1), got array of shape {p.shape}")
    if not np.isfinite(p).all():
        raise PlanningError(f"{name} contains non-finite values")
    return p


def path_length(path: np.ndarray) -> float:
    """Arc length (m) of the polyline through the path's xy points."""
    p = check_path(path)
    return float(np.hypot(*np.diff(p[:, :2], axis=0).T).sum()) if len(p) > 1 else 0.0


def reverse_length(path: np.ndarray) -> float:
    """Length (m) of the segments driven backwards (direction of travel opposite to the heading)."""
    p = check_path(path)
    if len(p) < 2:
        return 0.0
    d = np.diff(p[:, :2], axis=0)
    ds = np.hypot(d[:, 0], d[:, 1])
    heading = p[:-1, 2]
    along = d[:, 0] * np.cos(heading) + d[:, 1] * np.sin(heading)
    return float(ds[along < -1e-9].sum())


def advance_along(path: np.ndarray, arc_length_m: float) -> tuple[float, float, float]:
    """The pose ``arc_length_m`` along ``path`` (ego frame), linearly interpolated between its points.

    The yaw is the direction of travel of the segment the pose lies on, flipped by pi on segments driven in
    reverse (Reeds-Shepp paths), so it is the car's heading. Past the end the path's last point is returned
    (with the last segment's heading); a single-point path returns that point.
    """
    p = check_path(path)
    s = float(arc_length_m)
    if not math.isfinite(s) or s < 0:
        raise PlanningError(f"arc_length_m must be a finite, non-negative distance, got {arc_length_m!r}")
    if len(p) == 1:
        return float(p[0, 0]), float(p[0, 1]), float(p[0, 2])
    d = np.diff(p[:, :2], axis=0)
    ds = np.hypot(d[:, 0], d[:, 1])
    moving = np.flatnonzero(ds > 1e-9)
    if len(moving) == 0:
        return float(p[0, 0]), float(p[0, 1]), float(p[0, 2])
    cum = np.concatenate([[0.0], np.cumsum(ds)])
    if s >= cum[-1]:
        i, t = int(moving[-1]), 1.0
    else:
        i = int(np.searchsorted(cum, s, side="right") - 1)
        if ds[i] <= 1e-9:  # a repeated point: use the next moving segment
            i = int(moving[np.searchsorted(moving, i)])
        t = (s - cum[i]) / ds[i] if ds[i] > 0 else 0.0
    x = p[i, 0] + t * d[i, 0]
    y = p[i, 1] + t * d[i, 1]
    yaw = math.atan2(d[i, 1], d[i, 0])
    if math.cos(yaw - p[i, 2]) < 0:  # the segment is driven backwards: the car faces the other way
        yaw += math.pi
    yaw = (yaw + math.pi) % (2 * math.pi) - math.pi
    return float(x), float(y), float(yaw)


def first_blocked(is_free: np.ndarray) -> int:
    """Index of the first False in a bool array, or its length when all are True."""
    bad = np.flatnonzero(~np.asarray(is_free, bool))
    return int(bad[0]) if len(bad) else len(is_free)
