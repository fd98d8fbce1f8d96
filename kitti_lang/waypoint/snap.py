"""Road snapping: CNN-D's waypoint (the Gaussian's mean) moved onto the road the BEV shows.

The network places a turn's waypoint on the right branch but sometimes a metre or two short of its
carriageway, on the kerb or the pavement (route 00-r06 of the Table VI sweep: a crossing road that starts
2.7 m past the junction node). The mean is kept when it lies on road (``road`` or ``lane_marking`` cells)
at least ``inset_m`` (one cell) inside the road; otherwise it moves to the nearest such cell, but only when that
cell is within ``max_m`` (a waypoint far from any road, or outside the grid, is left alone: the map does
not say where it should be). Everything comes from the BEV, never from the road graph.
"""

from __future__ import annotations

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from kitti_lang.bev.distance import edt
from kitti_lang.data.labels import BEV_CHANNELS

DRIVABLE = tuple(BEV_CHANNELS.index(c) for c in ("road", "lane_marking"))
_DRIVABLE_LUT = np.isin(np.arange(256), DRIVABLE)  # channel index (uint8) -> drivable


class SnapSettings(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    enabled: bool = True
    inset_m: float = Field(0.25, ge=0, description="how far inside the road's edge a snapped waypoint lies")
    max_m: float = Field(3.0, gt=0, description="waypoints farther than this from such a cell are kept")


class RoadSnapper:
    """The drivable cells of one BEV (channel-index image), ready to snap any number of waypoints."""

    def __init__(self, label_img: np.ndarray, spec, settings: SnapSettings | None = None):
        from scipy import ndimage

        self.spec = spec
        self.settings = settings or SnapSettings()
        img = np.asarray(label_img)
        road = _DRIVABLE_LUT[img] if img.dtype == np.uint8 else np.isin(img, DRIVABLE)
        inset = self.settings.inset_m
        if 0.0 < inset <= spec.resolution and not road.all():
            # every road cell is at least one cell (its distance >= 1) from a non-road cell: the test below
            # keeps exactly the road cells
            self.ok = road
        else:
            self.ok = edt(road) * spec.resolution >= inset
        self._near = None  # (distance m, rows, cols) of the nearest ok cell, computed on first need
        self._any_ok = bool(self.ok.any())
        self._ok_cells = None  # (rows, cols) of the ok cells, on first need
        self._ndimage = ndimage

    def __call__(self, wp_ego: np.ndarray) -> np.ndarray:
        """The snapped waypoint (2,) in the ego frame (the input when it needs no snap or none is possible)."""
        wp = np.asarray(wp_ego, np.float64).reshape(2)
        rc = self.spec.ego_xy_to_rowcol(wp.reshape(1, 2))
        if not self.spec.in_grid(rc)[0] or not self._any_ok:
            return wp
        r, c = int(rc[0, 0]), int(rc[0, 1])
        if self.ok[r, c]:
            return wp
        if self._near is None:
            # the nearest ok cell of this one cell, when only one cell is nearest: the cell scipy's feature
            # transform below names (it is exact), at the distance it gives; on a tie, scipy decides
            if self._ok_cells is None:
                self._ok_cells = np.nonzero(self.ok)
            rr, cc = self._ok_cells
            d2 = (rr - r) ** 2 + (cc - c) ** 2
            k = int(np.argmin(d2))
            if np.count_nonzero(d2 == d2[k]) == 1:
                if np.sqrt(np.float64(d2[k])) * self.spec.resolution > self.settings.max_m:
                    return wp
                return self.spec.rowcol_to_ego_xy(np.array([[rr[k], cc[k]]]))[0].astype(np.float64)
            d, (ir, ic) = self._ndimage.distance_transform_edt(~self.ok, return_indices=True)
            self._near = (d * self.spec.resolution, ir, ic)
        d, ir, ic = self._near
        if d[r, c] > self.settings.max_m:
            return wp
        return self.spec.rowcol_to_ego_xy(np.array([[ir[r, c], ic[r, c]]]))[0].astype(np.float64)


def snap_waypoints(label_img: np.ndarray, waypoints: np.ndarray, spec, settings: SnapSettings | None = None) -> np.ndarray:
    """Snap (K, 2) ego-frame waypoints of one BEV; returns a new (K, 2) array."""
    s = RoadSnapper(label_img, spec, settings)
    return np.stack([s(w) for w in np.asarray(waypoints, np.float64).reshape(-1, 2)])
