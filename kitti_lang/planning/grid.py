"""Free space for planning, from a 9-channel BEV (numpy/scipy only; no ompl here).

- **Drivable** cells are the BEV channels ``road`` and ``lane_marking``. Everything else, including
  ``unlabelled`` (never observed, or sidewalk/other-ground), is non-drivable.
- **Inflation**: the planner moves the car's reference point (the ego origin, taken as the car's centre), so a
  cell is free only if *every point* of it is at least ``car_width/2 + margin`` from *every point* of every
  non-drivable cell (centre distance >= radius + one cell diagonal). The car's length is not inflated: it is a
  disc of its width at the reference point (see ``PlannerSettings``). Cells outside the BEV are not seen and cannot be entered: the
  state space is bounded by the BEV extent.
- **Ego clearing**: when the inflation blocks the start's own planning cell (the car stands closer to a kerb
  or a parked car than the inflation radius), the start's planning cell is made free, and so is every drivable
  cell of the car's footprint (``car_length x car_width`` centred at the ego, yaw 0) that is no closer to an
  obstacle than the ego is. The car is standing there; the clearing lets it move away from the kerb but not
  towards it. Without it such a car could never leave. The number of cells cleared is reported
  (``FreeSpace.cleared_cells`` and ``PlanResult.notes``); it is 0 in the normal case. A start surrounded by
  non-drivable cells stays enclosed (``plan`` returns "failed").
- **Planning grid**: the fine free mask is min-pooled by ``plan_resolution_m / bev resolution`` (a coarse cell
  is free only if all of its fine cells are), so a point that is free on the coarse grid is free on the fine
  grid. Out-of-range rows/columns of a partial block count as blocked.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from kitti_lang.data.labels import BEV_CHANNELS, CHANNEL_INDEX
from kitti_lang.planning.errors import PlanningError
from kitti_lang.planning.settings import GridGeometry, PlannerSettings

DRIVABLE_CHANNELS: tuple[str, ...] = ("road", "lane_marking")


def check_bev(bev: np.ndarray) -> np.ndarray:
    """Return the BEV as (H, W) uint8 or raise, naming the bad shape, dtype or values."""
    arr = np.asarray(bev)
    if arr.ndim != 2:
        raise PlanningError(
            f"Expected BEV channel-index image with shape (H, W), got array of shape {arr.shape}"
            + (" (a one-hot (C, H, W) stack? pass its argmax)" if arr.ndim == 3 else ""))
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
    """Inflated free space on the BEV grid and on the coarser planning grid.

    ``fine[r, c]`` / ``coarse[R, C]`` are True where the car's reference point may be. ``factor`` is the number
    of BEV cells per planning cell along each axis.
    """

    fine: np.ndarray
    coarse: np.ndarray
    geometry: GridGeometry
    factor: int
    cleared_cells: int

    @property
    def shape(self) -> tuple[int, int]:
        return self.fine.shape

    def xy_to_rowcol(self, xy: np.ndarray, coarse: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """Ego-frame points (N, 2) -> integer (row, col) indices (may be out of range)."""
        g = self.geometry
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        u = np.floor(g.ego_row + 0.5 - xy[:, 0] / g.resolution_m)
        v = np.floor(g.ego_col + 0.5 - xy[:, 1] / g.resolution_m)
        if coarse:
            u, v = np.floor(u / self.factor), np.floor(v / self.factor)
        return u.astype(np.int64), v.astype(np.int64)

    def rowcol_to_xy(self, rows: np.ndarray, cols: np.ndarray, coarse: bool = False) -> np.ndarray:
        """Cell centres -> ego-frame points (N, 2)."""
        g = self.geometry
        rows = np.asarray(rows, dtype=np.float64)
        cols = np.asarray(cols, dtype=np.float64)
        if coarse:  # centre of the k x k block, in fine-cell units
            rows, cols = rows * self.factor + 0.5 * (self.factor - 1), cols * self.factor + 0.5 * (self.factor - 1)
        return np.stack([(g.ego_row - rows) * g.resolution_m, (g.ego_col - cols) * g.resolution_m], axis=-1)

    def is_free(self, xy: np.ndarray, coarse: bool = False) -> np.ndarray:
        """(N,) bool: points inside the grid and on free cells."""
        grid = self.coarse if coarse else self.fine
        r, c = self.xy_to_rowcol(xy, coarse)
        inside = (r >= 0) & (c >= 0) & (r < grid.shape[0]) & (c < grid.shape[1])
        out = np.zeros(r.shape, bool)
        out[inside] = grid[r[inside], c[inside]]
        return out

    def extent(self) -> tuple[float, float, float, float]:
        """(x_min, x_max, y_min, y_max) of the BEV in the ego frame (cell edges)."""
        g = self.geometry
        h, w = self.fine.shape
        return ((g.ego_row - h + 0.5) * g.resolution_m, (g.ego_row + 0.5) * g.resolution_m,
                (g.ego_col - w + 0.5) * g.resolution_m, (g.ego_col + 0.5) * g.resolution_m)


def free_space(bev: np.ndarray, settings: PlannerSettings, geometry: GridGeometry | None = None) -> FreeSpace:
    """Inflate the BEV's non-drivable cells by the car (see module docs) and build both grids."""
    g = GridGeometry.of(geometry)
    drive = drivable_mask(bev)
    h, w = drive.shape
    if not (0 <= g.ego_row < h and 0 <= g.ego_col < w):
        raise PlanningError(f"ego cell ({g.ego_row}, {g.ego_col}) lies outside the BEV of shape {drive.shape}")
    ratio = settings.plan_resolution_m / g.resolution_m
    factor = int(round(ratio))
    if factor < 1 or abs(ratio - factor) > 1e-6:
        raise PlanningError(
            f"plan_resolution_m={settings.plan_resolution_m} must be a whole multiple of the BEV resolution "
            f"{g.resolution_m} m")
    # distance (m) from each cell centre to the nearest non-drivable cell centre (0 on non-drivable cells)
    dist = np.full(drive.shape, np.inf) if drive.all() else ndimage.distance_transform_edt(drive) * g.resolution_m
    # every point of a free cell is >= the radius from every point of a non-drivable cell: centre distance
    # minus two half-diagonals
    fine = dist >= settings.inflation_radius_m + math.sqrt(2.0) * g.resolution_m
    # ego clearing, only when the inflation blocks the start's own planning cell
    r0, c0 = (g.ego_row // factor) * factor, (g.ego_col // factor) * factor
    cleared = 0
    if not fine[r0:r0 + factor, c0:c0 + factor].all():
        xs = (g.ego_row - np.arange(h)) * g.resolution_m
        ys = (g.ego_col - np.arange(w)) * g.resolution_m
        rows = np.flatnonzero(np.abs(xs) <= 0.5 * settings.car_length_m)
        cols = np.flatnonzero(np.abs(ys) <= 0.5 * settings.car_width_m)
        footprint = np.zeros_like(fine)
        footprint[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1] = True
        # drivable footprint cells no closer to an obstacle than the ego's planning cell: the car may move
        # away from a kerb, not towards it
        d_start = dist[r0:r0 + factor, c0:c0 + factor].min()
        clear = footprint & drive & (dist >= d_start - 1e-9)
        clear[r0:r0 + factor, c0:c0 + factor] = True
        cleared = int((clear & ~fine).sum())
        fine = fine | clear
    # coarse planning grid: min-pool, padding with blocked cells
    hp, wp = -(-h // factor), -(-w // factor)
    pad = np.zeros((hp * factor, wp * factor), bool)
    pad[:h, :w] = fine
    coarse = pad.reshape(hp, factor, wp, factor).all(axis=(1, 3))
    return FreeSpace(fine=fine, coarse=coarse, geometry=g, factor=factor, cleared_cells=cleared)

