"""Euclidean distance transform of a 2-D grid mask: the same numbers as ``scipy.ndimage.distance_transform_edt``,
about 3x faster (the replay computes several per step: free space, hole filling, road snapping).

OpenCV's exact transform (``cv2.DIST_MASK_PRECISE``, Felzenszwalb's algorithm) gives the distance from each
nonzero cell to the nearest zero cell as float32; the squared distance between two cells is an integer, which
float32 holds exactly below 2**24 and which rounding its square recovers exactly. scipy returns the float64
square root of that same integer, so :func:`edt` returns ``sqrt`` of the recovered integer, bit for bit what
scipy returns (tests/test_bev_distance.py compares them). Outside the image there is no zero cell, as in scipy.
A mask with no zero cell (scipy then measures to a cell outside), a mask too large for float32 to be exact, or
anything but a 2-D array is handed to scipy itself.
"""

from __future__ import annotations

import numpy as np

_EXACT_MAX_SIDE = 2048  # (2 * 2048**2) < 2**24: every squared distance is exact in float32


def _scipy(mask: np.ndarray) -> np.ndarray:
    from scipy import ndimage

    return ndimage.distance_transform_edt(mask)


def _fast_ok(m: np.ndarray) -> bool:
    return m.ndim == 2 and m.size > 0 and max(m.shape) <= _EXACT_MAX_SIDE and not m.all()


def edt_squared(mask) -> np.ndarray:
    """(H, W) float64: the squared Euclidean distance (in cells) of each True cell to the nearest False cell,
    0 on False cells; exact integers. For a mask that :func:`edt` hands to scipy: the square of scipy's result."""
    m = np.asarray(mask, dtype=bool)
    if not _fast_ok(m):
        return _scipy(m) ** 2
    import cv2

    d = cv2.distanceTransform(np.ascontiguousarray(m).view(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
    d2 = d.astype(np.float64)
    np.multiply(d2, d2, out=d2)
    return np.rint(d2, out=d2)


def edt_within(mask, k: int) -> np.ndarray:
    """(H, W) bool: ``edt(mask) <= k`` for a whole number ``k >= 0``, the same cells. The squared distances are
    integers, so ``d <= k`` exactly when ``d * d < k * k + 0.5``: the float32 distance is compared with
    ``sqrt(k * k + 0.5)``, which lies ~0.25 / k away from every possible distance (float32 is ~1e-5 off at
    most), without the float64 squares."""
    k = int(k)
    m = np.asarray(mask, dtype=bool)
    if k < 0:
        raise ValueError(f"edt_within: k must be >= 0, got {k}")
    if not _fast_ok(m) or k > _EXACT_MAX_SIDE:
        return _scipy(m) <= k
    import cv2

    d = cv2.distanceTransform(np.ascontiguousarray(m).view(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
    return d <= np.float32(np.sqrt(k * k + 0.5))


def edt(mask) -> np.ndarray:
    """``scipy.ndimage.distance_transform_edt(mask)`` (no sampling, no indices), the same float64 values."""
    m = np.asarray(mask, dtype=bool)
    if not _fast_ok(m):
        return _scipy(m)
    return np.sqrt(edt_squared(m))
