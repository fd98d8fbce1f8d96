"""Road snapping of CNN-D's mean: off-road waypoints near a road move onto it, everything else stays."""

from __future__ import annotations

import numpy as np
import pytest

from kitti_lang.bev import BevSpec
from kitti_lang.data.labels import CHANNEL_INDEX
from kitti_lang.waypoint.snap import RoadSnapper, SnapSettings, snap_waypoints

SPEC = BevSpec()
ROAD, VEG = CHANNEL_INDEX["road"], CHANNEL_INDEX["vegetation"]


def crossing_road(x_lo=8.0, x_hi=15.0):
    """Vegetation everywhere except a road band x in [x_lo, x_hi] (ego frame) across the whole width."""
    img = np.full(SPEC.shape, VEG, np.uint8)
    xy = SPEC.cell_centres_ego()
    img[(xy[..., 0] >= x_lo) & (xy[..., 0] <= x_hi)] = ROAD
    return img


def test_a_waypoint_on_the_kerb_moves_inside_the_road():
    s = RoadSnapper(crossing_road(), SPEC)
    out = s(np.array([6.5, -12.0]))  # 1.5 m short of the road's near edge
    assert 8.0 <= out[0] <= 8.0 + SnapSettings().inset_m + SPEC.resolution
    assert out[1] == pytest.approx(-12.0, abs=SPEC.resolution)


def test_waypoints_on_the_road_far_from_it_or_outside_the_grid_stay():
    img = crossing_road()
    wps = np.array([[11.0, -5.0], [2.0, 3.0], [40.0, 0.0]])  # on the road; 6 m from it; beyond the grid
    np.testing.assert_array_equal(snap_waypoints(img, wps, SPEC), wps)


def test_disabled_or_no_road_at_all_changes_nothing():
    wp = np.array([6.5, -12.0])
    np.testing.assert_array_equal(RoadSnapper(np.full(SPEC.shape, VEG, np.uint8), SPEC)(wp), wp)
    assert SnapSettings(enabled=False).enabled is False


def test_cnn_d_snaps_and_keeps_its_own_mean(tmp_path):
    from kitti_lang.waypoint import WaypointPredictor

    p = WaypointPredictor.load("cnn-d")
    assert p.snap.enabled
    pred = p.predict(crossing_road(), "R")
    assert pred.mean_ego is not None and pred.mean_ego.shape == (2,)
    grid = p.predict_grid(crossing_road()[None], tokens=["R"])["waypoint"][0, 0]
    np.testing.assert_allclose(grid, pred.waypoint_ego, atol=1e-4)
    assert WaypointPredictor.load("ed").snap.enabled is False
