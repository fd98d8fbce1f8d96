"""Free space for planning, from a 9-channel BEV (numpy/scipy only; no ompl here).

Cell geometry is :class:`kitti_lang.bev.BevSpec`'s (``row = floor(ego_row - x / res)``; the ego sits on the
corner shared by four cells); this module only uses its conversions.

- **Drivable** cells are the BEV channels ``road`` and ``lane_marking``. Everything else, including
  ``unlabelled`` (never observed, or sidewalk/other-ground), is non-drivable.
- **Holes**: a registered map leaves unobserved specks inside the road where no beam hit (far from the
  drive, between scan rings). Inflated, each would block a car-wide disc, so ``unlabelled`` cells that a
  morphological closing of the drivable mask with a disc of ``fill_holes_m`` fills are drivable. Observed
  obstacles (poles, vehicles, buildings, ...) are never filled; wide unlabelled areas stay non-drivable.
  Within ``blind_radius_m`` of the ego the closing uses that radius: the HDL-64E never sees the ground
  within a few metres of itself, so a map built from sparse scans (the motorway of 01 at 2.3 m/frame,
  scanned every 10th frame) leaves an unseen patch around every recorded pose.
- **Inflation**: the planner moves the car's reference point (the ego origin, taken as the car's centre), so a
  cell is free only if *every point* of it is at least ``car_width/2 + margin`` from *every point* of every
  non-drivable cell (centre distance >= radius + one cell diagonal). The car's length is not inflated: it is a
  disc of its width at the reference point (see ``PlannerSettings``). Cells outside the BEV are unseen and
  cannot be entered: the state space is bounded by the BEV extent.
- **Ego clearing**: when the inflation blocks the start's planning cell (the one holding the ego point; the
  car stands closer to a kerb or a parked car than the inflation radius), that cell is made free, and so is
  every drivable cell of the car's footprint (``car_length x car_width`` centred at the ego, yaw 0) that is no
  closer to an obstacle than the start cell is. The car is standing there; the clearing lets it move away from the kerb but not towards it.
  Without it such a car could never leave. The number of cells cleared is reported
  (``FreeSpace.cleared_cells`` and ``PlanResult.notes``); it is 0 in the normal case. A start surrounded by
  non-drivable cells stays enclosed (``plan`` returns "failed").
- **Planning grid**: the fine free mask is min-pooled by ``plan_resolution_m / bev resolution`` (a coarse cell
  is free only if all of its fine cells are), so a point that is free on the coarse grid is free on the fine
  grid. Missing rows/columns of a partial block at the far edge count as blocked.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from kitti_lang.bev.distance import edt, edt_within
from kitti_lang.bev.spec import BevSpec
from kitti_lang.data.labels import BEV_CHANNELS, CHANNEL_INDEX
from kitti_lang.planning.errors import PlanningError
from kitti_lang.planning.settings import PlannerSettings

DRIVABLE_CHANNELS: tuple[str, ...] = ("road", "lane_marking")


def check_bev(bev: np.ndarray, spec: BevSpec | None = None) -> np.ndarray:
    """Return the BEV as (H, W) uint8 or raise, naming the bad shape, dtype or values."""
    arr = np.asarray(bev)
    if arr.ndim != 2:
        raise PlanningError(
            f"Expected BEV channel-index image with shape (H, W), got array of shape {arr.shape}"
            + (" (a one-hot (C, H, W) stack? pass its argmax)" if arr.ndim == 3 else ""))
    if spec is not None and arr.shape != spec.shape:
        raise PlanningError(f"BEV shape {arr.shape} does not match its BevSpec {spec.shape}")
    if not np.issubdtype(arr.dtype, np.integer):
        raise PlanningError(f"Expected BEV of integer dtype (uint8 channel indices), got {arr.dtype}")
    if arr.size and (arr.min() < 0 or arr.max() >= len(BEV_CHANNELS)):
        raise PlanningError(
            f"BEV values must be channel indices 0..{len(BEV_CHANNELS) - 1}, got range {arr.min()}..{arr.max()}")
    return arr.astype(np.uint8, copy=False)


def drivable_mask(bev: np.ndarray) -> np.ndarray:
    """(H, W) bool: True on road and lane-marking cells."""
    bev = check_bev(bev)
    lut = np.zeros(len(BEV_CHANNELS), bool)
    for name in DRIVABLE_CHANNELS:
        lut[CHANNEL_INDEX[name]] = True
    return lut[bev]


@dataclass(frozen=True)
class FreeSpace:
    """Inflated free space on the BEV grid (``fine``) and on the coarser planning grid (``coarse``).

    ``fine[r, c]`` / ``coarse[R, C]`` are True where the car's reference point may be; coarse cell ``(R, C)``
    covers fine rows ``R*factor .. R*factor + factor - 1`` (and columns likewise).
    """

    fine: np.ndarray
    coarse: np.ndarray
    spec: BevSpec
    factor: int
    cleared_cells: int
    clearance: np.ndarray | None = None  # (H, W) metres from each cell centre to the nearest non-drivable one

    def with_clearance(self, radius_m: float) -> "FreeSpace | None":
        """The free space for a reference point kept ``radius_m`` (> the car's inflation) from every
        non-drivable cell, on the same grids, without ego clearing; ``None`` when the start cell is not in it."""
        if self.clearance is None:
            return None
        fine = self.clearance >= radius_m + math.sqrt(2.0) * self.spec.resolution
        fine &= self.fine
        coarse = _min_pool(fine, self.factor)
        rows, cols = _start_block(self.spec, self.factor)
        if not fine[rows, cols].all():
            return None
        fine.setflags(write=False)
        coarse.setflags(write=False)
        return FreeSpace(fine=fine, coarse=coarse, spec=self.spec, factor=self.factor, cleared_cells=0,
                         clearance=self.clearance)

    def xy_to_rowcol(self, xy: np.ndarray, coarse: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """Ego-frame points (N, 2) -> integer (rows, cols) (may be out of range)."""
        rc_f = self.spec.ego_xy_to_rowcol_f(np.asarray(xy, dtype=np.float64).reshape(-1, 2))
        if coarse:
            rc_f = rc_f / self.factor
        rc = np.floor(rc_f).astype(np.int64)
        return rc[:, 0], rc[:, 1]

    def rowcol_to_xy(self, rows: np.ndarray, cols: np.ndarray, coarse: bool = False) -> np.ndarray:
        """Cell centres -> ego-frame points (N, 2)."""
        rc = np.stack([np.asarray(rows, np.float64), np.asarray(cols, np.float64)], -1)
        if coarse:  # centre of the k x k block as a continuous fine position, minus 0.5 (BevSpec's convention)
            rc = rc * self.factor + 0.5 * self.factor - 0.5
        return self.spec.rowcol_to_ego_xy(rc)

    def is_free(self, xy: np.ndarray, coarse: bool = False) -> np.ndarray:
        """(N,) bool: points inside the grid and on free cells."""
        grid = self.coarse if coarse else self.fine
        r, c = self.xy_to_rowcol(xy, coarse)
        inside = (r >= 0) & (c >= 0) & (r < grid.shape[0]) & (c < grid.shape[1])
        out = np.zeros(r.shape, bool)
        out[inside] = grid[r[inside], c[inside]]
        return out

    def start_cells(self) -> tuple[slice, slice]:
        """Fine-grid (rows, cols) slices of the planning cell holding the ego point (0, 0)."""
        return _start_block(self.spec, self.factor)


def _start_block(spec: BevSpec, k: int) -> tuple[slice, slice]:
    r, c = np.floor(spec.ego_xy_to_rowcol_f(np.zeros(2)) / k).astype(int) * k
    return slice(r, r + k), slice(c, c + k)


def disc_closing(mask: np.ndarray, k: int) -> np.ndarray:
    """``ndimage.binary_closing(mask, structure=disc)`` with the disc ``x*x + y*y <= k*k`` (cells), the same
    cells (border value 0, as scipy's), by two Euclidean distance transforms (:mod:`kitti_lang.bev.distance`):
    O(cells) for any radius, where the structuring-element version costs O(cells * k^2) (about 200 ms for the
    6 m blind circle with scipy). Small discs (``k <= 8``, the hole filling) use OpenCV's morphology directly."""
    if k <= 0:
        return mask.copy()
    if not mask.any():
        return np.zeros_like(mask)
    if k <= _MORPH_MAX_K and mask.ndim == 2:
        return _disc_closing_morph(mask, k)
    dilated = edt_within(~mask, k) if not mask.all() else np.ones_like(mask)
    # erosion: outside the image counts as not in the set. A ring of one False cell is enough: the outside cell
    # nearest to any cell of the image is in that ring (straight across the nearest edge)
    eroded = ~edt_within(np.pad(dilated, 1, constant_values=False), k)
    return eroded[1:-1, 1:-1]


_MORPH_MAX_K = 8  # up to this radius a direct closing with the disc (OpenCV) is faster than two distance transforms


@lru_cache(maxsize=16)
def _disc(k: int) -> np.ndarray:
    y, x = np.ogrid[-k:k + 1, -k:k + 1]
    disc = (x * x + y * y <= k * k).astype(np.uint8)
    disc.setflags(write=False)
    return disc


def _disc_closing_morph(mask: np.ndarray, k: int) -> np.ndarray:
    """:func:`disc_closing` for a small disc: OpenCV's dilation then erosion with the (symmetric) disc, every cell
    outside the image 0 in both (scipy's border value), the same cells as the distance-transform version."""
    import cv2

    disc = _disc(k)
    m = np.ascontiguousarray(mask, dtype=bool).view(np.uint8)
    dilated = cv2.dilate(m, disc, borderType=cv2.BORDER_CONSTANT, borderValue=0)
    return cv2.erode(dilated, disc, borderType=cv2.BORDER_CONSTANT, borderValue=0).view(bool)


@lru_cache(maxsize=8)
def _blind_circle(spec: BevSpec, h: int, w: int, kb: int) -> tuple[np.ndarray, tuple[slice, slice] | None]:
    """(cells within ``kb`` cells of the ego corner (read-only), the window around them that a closing with a
    disc of radius ``kb`` reads: 2 * kb + 1 cells beyond on every side, clipped; None when no cell is near)."""
    rc = spec.ego_xy_to_rowcol_f(np.zeros(2))
    rr, cc = np.ogrid[:h, :w]
    near = (rr + 0.5 - rc[0]) ** 2 + (cc + 0.5 - rc[1]) ** 2 <= kb * kb
    near.setflags(write=False)
    rows, cols = np.flatnonzero(near.any(1)), np.flatnonzero(near.any(0))
    if not len(rows):
        return near, None
    m = 2 * kb + 1
    box = (slice(max(0, rows[0] - m), min(h, rows[-1] + 1 + m)), slice(max(0, cols[0] - m), min(w, cols[-1] + 1 + m)))
    return near, box


def free_space(bev: np.ndarray, settings: PlannerSettings, spec: BevSpec | None = None) -> FreeSpace:
    """Inflate the BEV's non-drivable cells by the car (see module docs) and build both grids."""
    if spec is None:
        spec = BevSpec()
    elif not isinstance(spec, BevSpec):
        raise PlanningError(f"spec must be a kitti_lang.bev.BevSpec, got {type(spec).__name__}")
    bev = check_bev(bev, spec)
    drive = drivable_mask(bev)
    h, w = drive.shape
    res = spec.resolution
    k = int(round(settings.fill_holes_m / res))
    if k > 0 and drive.any():
        closed = disc_closing(drive, k)
        unl = bev == CHANNEL_INDEX["unlabelled"]
        drive = drive | (closed & unl)
        kb = int(round(settings.blind_radius_m / res))
        if kb > k:
            near, box = _blind_circle(spec, h, w, kb)
            if box is not None:
                # the closing is needed only on the circle: on the window that reaches 2 * kb + 1 cells beyond
                # it, the cells of the circle close exactly as on the whole BEV (a closing with a disc of radius
                # kb reads the mask at most 2 * kb cells away)
                closed_b = disc_closing(drive[box], kb)
                drive[box] |= closed_b & unl[box] & near[box]
    if not (0 < spec.ego_row < h and 0 < spec.ego_col < w):
        raise PlanningError(f"ego corner ({spec.ego_row}, {spec.ego_col}) is not inside the BEV of shape {drive.shape}")
    ratio = settings.plan_resolution_m / res
    factor = int(round(ratio))
    if factor < 1 or abs(ratio - factor) > 1e-6:
        raise PlanningError(
            f"plan_resolution_m={settings.plan_resolution_m} must be a whole multiple of the BEV resolution {res} m")
    # distance (m) from each cell centre to the nearest non-drivable cell centre (0 on non-drivable cells)
    dist = np.full(drive.shape, np.inf) if drive.all() else edt(drive) * res
    # every point of a free cell is >= the radius from every point of a non-drivable cell: centre distance
    # minus two half-diagonals
    fine = dist >= settings.inflation_radius_m + math.sqrt(2.0) * res
    rows, cols = _start_block(spec, factor)
    cleared = 0
    if not fine[rows, cols].all():
        centres = spec.cell_centres_ego()
        footprint = (np.abs(centres[..., 0]) <= 0.5 * settings.car_length_m) & \
            (np.abs(centres[..., 1]) <= 0.5 * settings.car_width_m)
        d_start = dist[rows, cols].min()
        clear = footprint & drive & (dist >= d_start - 1e-9)
        clear[rows, cols] = True
        cleared = int((clear & ~fine).sum())
        fine = fine | clear
    coarse = _min_pool(fine, factor)
    fine.setflags(write=False)
    coarse.setflags(write=False)
    dist.setflags(write=False)
    return FreeSpace(fine=fine, coarse=coarse, spec=spec, factor=factor, cleared_cells=cleared, clearance=dist)


def _min_pool(fine: np.ndarray, factor: int) -> np.ndarray:
    """Coarse planning grid: a coarse cell is free only if all its fine cells are (partial blocks: blocked)."""
    h, w = fine.shape
    if h % factor == 0 and w % factor == 0:  # whole blocks: AND of the factor**2 strided views (the same cells)
        out = fine[::factor, ::factor].copy()
        for i in range(factor):
            for j in range(factor):
                if i or j:
                    out &= fine[i::factor, j::factor]
        return out
    hp, wp = -(-h // factor), -(-w // factor)
    pad = np.zeros((hp * factor, wp * factor), bool)
    pad[:h, :w] = fine
    return pad.reshape(hp, factor, wp, factor).all(axis=(1, 3))
