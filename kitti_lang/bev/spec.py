"""The BEV grid: size, resolution, where the ego sits, and which heights count.

Geometry (the single source of truth; nothing else re-derives it)::

    ego frame: x forward, y left, z up (metres)
    row 0 = farthest ahead (+x), column 0 = farthest left (+y); the ego looks up the image

    row_f = ego_row - x / resolution        row = floor(row_f)
    col_f = ego_col - y / resolution        col = floor(col_f)

The ego (x = y = 0) sits on the **corner** shared by cells ``(ego_row - 1, ego_col - 1)``,
``(ego_row - 1, ego_col)``, ``(ego_row, ego_col - 1)`` and ``(ego_row, ego_col)``; cell ``(r, c)`` covers
``x in ((ego_row - r - 1) * res, (ego_row - r) * res]`` and likewise for y. With the defaults (0.25 m,
128 x 128, ego at row 104, column 64) the grid sees **26 m ahead, 6 m behind and 16 m to each side**:
the paper's look-ahead of 20-30 m with a little context behind the car.

Heights: BEV point clouds (a query of the map database, or a raw scan) carry z in the ego frame
*relative to the LiDAR*, so the ground is at about ``-1.73`` m on KITTI. :class:`HeightRule` keeps the
points that describe what a car can touch: from ``z_min`` (well below the road: deeper points are
reflections and noise) to ``z_max`` (about 3.2 m above the road: tree canopy, balconies and bridges over
the road are ignored, so they do not hide the road beneath them). Poles and traffic lights are tall, thin
and mounted high, so their channels count up to ``z_max_tall``.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

from kitti_lang.data.labels import BEV_CHANNELS, CHANNEL_INDEX
from kitti_lang.errors import ConfigError

KITTI_LIDAR_HEIGHT = 1.73  # m above the road (KITTI's HDL-64E mount; the synthetic worlds use the same)


@dataclass(frozen=True)
class HeightRule:
    """Which points of a BEV point cloud count, by height z relative to the LiDAR (ground ~ -1.73 m).

    A point counts when ``z_min <= z <= z_max``, or ``z_min <= z <= z_max_tall`` for a point whose
    channel is in ``tall_channels``."""

    z_min: float = -3.0
    z_max: float = 1.5
    z_max_tall: float = 6.0
    tall_channels: tuple[str, ...] = ("pole", "traffic_light")

    def __post_init__(self):
        if not self.z_min < self.z_max <= self.z_max_tall:
            raise ConfigError(f"height rule needs z_min < z_max <= z_max_tall, got {self.z_min}, {self.z_max}, {self.z_max_tall}")
        bad = [c for c in self.tall_channels if c not in CHANNEL_INDEX]
        if bad:
            raise ConfigError(f"height rule: unknown tall channel(s) {bad}; channels are {', '.join(BEV_CHANNELS)}")

    def z_max_per_channel(self) -> np.ndarray:
        """float64 (9,): the upper height bound for each BEV channel."""
        zmax = np.full(len(BEV_CHANNELS), self.z_max)
        for c in self.tall_channels:
            zmax[CHANNEL_INDEX[c]] = self.z_max_tall
        return zmax

    def keep(self, z: np.ndarray, channel_idx: np.ndarray) -> np.ndarray:
        """bool mask of the points that count."""
        z = np.asarray(z)
        return (z >= self.z_min) & (z <= self.z_max_per_channel()[np.asarray(channel_idx)])


@dataclass(frozen=True)
class BevSpec:
    """A BEV grid in the ego frame. Frozen and hashable: databases cache per spec.

    ``ground_z`` and ``obstacle_height`` define the occupancy variant (see :func:`kitti_lang.bev.occupancy`):
    a counted point higher than ``ground_z + obstacle_height`` is an obstacle."""

    resolution: float = 0.25
    rows: int = 128
    cols: int = 128
    ego_row: int = 104
    ego_col: int = 64
    height: HeightRule = field(default_factory=HeightRule)
    ground_z: float = -KITTI_LIDAR_HEIGHT
    obstacle_height: float = 0.3

    def __post_init__(self):
        if not (self.resolution > 0 and np.isfinite(self.resolution)):
            raise ConfigError(f"BEV resolution must be a positive number of metres, got {self.resolution}")
        if self.rows < 1 or self.cols < 1 or self.rows * self.cols > 1 << 24:
            raise ConfigError(f"BEV size must be between 1x1 and 4096x4096 cells, got {self.rows}x{self.cols}")
        if not (0 <= self.ego_row <= self.rows and 0 <= self.ego_col <= self.cols):
            raise ConfigError(f"BEV ego cell ({self.ego_row}, {self.ego_col}) must lie within the "
                              f"{self.rows}x{self.cols} grid (0..rows, 0..cols)")
        if self.obstacle_height <= 0:
            raise ConfigError(f"BEV obstacle_height must be positive, got {self.obstacle_height}")

    # ---- sizes -------------------------------------------------------------------------------------------
    @property
    def shape(self) -> tuple[int, int]:
        return (self.rows, self.cols)

    @property
    def ahead_m(self) -> float:
        return self.ego_row * self.resolution

    @property
    def behind_m(self) -> float:
        return (self.rows - self.ego_row) * self.resolution

    @property
    def left_m(self) -> float:
        return self.ego_col * self.resolution

    @property
    def right_m(self) -> float:
        return (self.cols - self.ego_col) * self.resolution

    @property
    def reach_m(self) -> float:
        """Distance from the ego to the farthest corner of the grid."""
        return float(np.hypot(max(self.ahead_m, self.behind_m), max(self.left_m, self.right_m)))

    def extent(self) -> tuple[float, float, float, float]:
        """(x_min, x_max, y_min, y_max) of the grid in the ego frame (m)."""
        return (-self.behind_m, self.ahead_m, -self.right_m, self.left_m)

    def corners_ego(self) -> np.ndarray:
        """(4, 2) grid corners in the ego frame, in order: ahead-left, ahead-right, behind-right, behind-left."""
        x0, x1, y0, y1 = self.extent()
        return np.array([[x1, y1], [x1, y0], [x0, y0], [x0, y1]], dtype=np.float64)

    # ---- conversions -------------------------------------------------------------------------------------
    def ego_xy_to_rowcol_f(self, xy: np.ndarray) -> np.ndarray:
        """Continuous (row, col) of ego-frame points (..., 2): cell (r, c) spans [r, r+1) x [c, c+1)."""
        xy = _check_xy(xy, "ego_xy_to_rowcol_f")
        out = np.empty(xy.shape, np.float64)  # the two columns computed in place (np.stack of them, cheaper)
        np.divide(xy[..., 0], self.resolution, out=out[..., 0])
        np.subtract(self.ego_row, out[..., 0], out=out[..., 0])
        np.divide(xy[..., 1], self.resolution, out=out[..., 1])
        np.subtract(self.ego_col, out[..., 1], out=out[..., 1])
        return out

    def ego_xy_to_rowcol(self, xy: np.ndarray) -> np.ndarray:
        """Integer (row, col) cells (..., 2) int64 of ego-frame points; may lie outside the grid (see ``in_grid``)."""
        return np.floor(self.ego_xy_to_rowcol_f(xy)).astype(np.int64)

    def rowcol_to_ego_xy(self, rc: np.ndarray) -> np.ndarray:
        """Ego-frame (x, y) of cell centres for integer cells (..., 2). Fractional input is read as a
        continuous (row_f, col_f) position minus 0.5, i.e. ``rowcol_to_ego_xy(ego_xy_to_rowcol_f(p) - 0.5) == p``."""
        rc = np.asarray(rc, dtype=np.float64)
        if rc.shape[-1:] != (2,):
            raise ConfigError(f"rowcol_to_ego_xy: expected (..., 2) row/col array, got shape {rc.shape}")
        return np.stack([(self.ego_row - rc[..., 0] - 0.5) * self.resolution,
                         (self.ego_col - rc[..., 1] - 0.5) * self.resolution], -1)

    def world_to_rowcol_affine(self, x: float, y: float, yaw: float) -> tuple[np.ndarray, np.ndarray]:
        """``(M, o)`` with ``rowcol_f = xy_world @ M + o`` for the ego at world pose (x, y, yaw): the same map as
        ``ego_xy_to_rowcol_f(world2ego(xy))``, folded into one affine step for fast projection of many points."""
        c, s, r = np.cos(yaw), np.sin(yaw), self.resolution
        # ego x = c*(X-x) + s*(Y-y); ego y = -s*(X-x) + c*(Y-y); row_f = ego_row - ex/r; col_f = ego_col - ey/r
        M = np.array([[-c / r, s / r], [-s / r, -c / r]], dtype=np.float64)
        o = np.array([self.ego_row + (c * x + s * y) / r, self.ego_col + (-s * x + c * y) / r], dtype=np.float64)
        return M, o

    def window_world(self, x: float, y: float, yaw: float) -> np.ndarray:
        """(4, 2) world corners of the grid for the ego at (x, y, yaw) (order of :meth:`corners_ego`)."""
        c, s = np.cos(yaw), np.sin(yaw)
        e = self.corners_ego()
        return np.stack([c * e[:, 0] - s * e[:, 1] + x, s * e[:, 0] + c * e[:, 1] + y], 1)

    def in_grid(self, rc: np.ndarray) -> np.ndarray:
        """bool (...,): which integer cells lie inside the grid."""
        rc = np.asarray(rc)
        return (rc[..., 0] >= 0) & (rc[..., 0] < self.rows) & (rc[..., 1] >= 0) & (rc[..., 1] < self.cols)

    def in_window(self, xy: np.ndarray) -> np.ndarray:
        """bool (...,): which ego-frame points fall in a grid cell (the query window)."""
        return self.in_grid(self.ego_xy_to_rowcol(xy))

    def cell_centres_ego(self) -> np.ndarray:
        """(rows, cols, 2) ego-frame (x, y) of every cell centre."""
        r, c = np.meshgrid(np.arange(self.rows), np.arange(self.cols), indexing="ij")
        return self.rowcol_to_ego_xy(np.stack([r, c], -1))

    def as_dict(self) -> dict:
        return asdict(self)


def _check_xy(xy, what: str) -> np.ndarray:
    xy = np.asarray(xy, dtype=np.float64)
    if xy.ndim == 0 or xy.shape[-1] < 2:
        raise ConfigError(f"{what}: expected points with shape (..., 2) or (..., 3), got shape {xy.shape}")
    return xy[..., :2]
