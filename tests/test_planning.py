"""The OMPL planner adapter on realistic synthetic BEVs: free paths, goals, fallbacks, input checks."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydantic import ValidationError

from kitti_lang.bev import BevSpec
from kitti_lang.data.labels import CHANNEL_INDEX
from kitti_lang.planning import (
    PlannerSettings, PlanningError, advance_along, default_goal_yaw, free_space, path_length,
    plan, reverse_length,
)
from tests.fixtures import planning_scenarios as S

SCENARIOS = {s.name: s for s in S.scenarios()}
SETTINGS = PlannerSettings()


def dense_xy(path: np.ndarray, step: float = 0.05) -> np.ndarray:
    """Every path point plus points every ``step`` m on the segments between them."""
    pts = [path[:1, :2]]
    for a, b in zip(path[:-1, :2], path[1:, :2]):
        n = max(1, int(math.ceil(np.hypot(*(b - a)) / step)))
        t = np.arange(1, n + 1)[:, None] / n
        pts.append(a + t * (b - a))
    return np.concatenate(pts)


def clearance(xy: np.ndarray, bev: np.ndarray, spec: BevSpec = BevSpec()) -> np.ndarray:
    """Exact distance (m) from each point to the nearest non-drivable cell (as a square)."""
    blocked = ~np.isin(bev, [CHANNEL_INDEX["road"], CHANNEL_INDEX["lane_marking"]])
    centres = spec.cell_centres_ego()[blocked]
    h = 0.5 * spec.resolution
    out = np.full(len(xy), np.inf)
    for i, (x, y) in enumerate(xy):
        if len(centres):
            dx = np.maximum(np.abs(centres[:, 0] - x) - h, 0.0)
            dy = np.maximum(np.abs(centres[:, 1] - y) - h, 0.0)
            out[i] = np.sqrt(dx * dx + dy * dy).min()
    return out


def assert_free(result, bev, settings=SETTINGS):
    """Every point of the path (and every 5 cm between its points) is on the inflated free grid, and, outside
    the car's own start footprint, at least the inflation radius from every non-drivable cell."""
    fs = free_space(bev, settings)
    pts = dense_xy(result.path)
    free = fs.is_free(pts)
    assert free.all(), f"{(~free).sum()} path points on inflated obstacle cells ({result.reason})"
    away = (np.abs(pts[:, 0]) > 0.5 * settings.car_length_m) | (np.abs(pts[:, 1]) > 0.5 * settings.car_width_m)
    c = clearance(pts[away][::3], bev)
    assert (c >= settings.inflation_radius_m - 1e-9).all(), f"clearance {c.min():.3f} m < radius"


@pytest.mark.parametrize("name", list(SCENARIOS))
def test_scenarios_reach_the_goal_on_free_cells(name):
    s = SCENARIOS[name]
    r = plan(s.bev, s.goal_xy)
    assert r.status == "exact", r.reason
    np.testing.assert_allclose(r.path[0], [0, 0, 0], atol=1e-9)
    assert math.dist(r.path[-1, :2], s.goal_xy) <= SETTINGS.goal_tolerance_m + 1e-6
    assert r.length_m == pytest.approx(path_length(r.path))
    assert r.length_m >= math.hypot(*s.goal_xy) - 1e-6
    assert r.length_m < 1.6 * math.hypot(*s.goal_xy), "shortcutting should leave no large detours"
    assert np.hypot(*np.diff(r.path[:, :2], axis=0).T).max() <= 1.05 * SETTINGS.path_step_m
    assert not r.path.flags.writeable
    assert_free(r, s.bev)


def test_reeds_shepp_paths_respect_the_turning_radius():
    s = SCENARIOS["4way-left"]
    r = plan(s.bev, s.goal_xy)
    d = np.diff(r.path, axis=0)
    ds = np.hypot(d[:, 0], d[:, 1])
    dyaw = np.abs((d[:, 2] + np.pi) % (2 * np.pi) - np.pi)
    assert (dyaw <= ds / SETTINGS.turning_radius_m + 1e-3).all()
    # it turns left: the heading ends near +90 deg
    tol = math.radians(SETTINGS.goal_yaw_tolerance_deg)
    assert r.path[-1, 2] == pytest.approx(default_goal_yaw(s.goal_xy), abs=tol + 0.05)
    assert r.path[-1, 2] > math.radians(45)


def test_exact_goal_heading_when_no_tolerance():
    s = SCENARIOS["4way-left"]
    settings = PlannerSettings(goal_yaw_tolerance_deg=0.0)
    r = plan(s.bev, s.goal_xy, math.pi / 2, settings=settings)
    assert r.status == "exact"
    assert r.path[-1, 2] == pytest.approx(math.pi / 2, abs=0.1)
    assert_free(r, s.bev, settings)


def test_straight_road_uses_the_direct_curve():
    s = SCENARIOS["straight"]
    r = plan(s.bev, (20.0, 0.0), 0.0)
    assert (r.method, r.iterations) == ("direct", 0)
    assert r.length_m == pytest.approx(20.0, abs=0.05)
    assert np.abs(r.path[:, 1]).max() < 1e-6


def test_parked_car_is_avoided_with_clearance():
    s = SCENARIOS["parked-car"]
    r = plan(s.bev, s.goal_xy)
    assert r.status == "exact" and r.method != "direct"
    alongside = (r.path[:, 0] > 9.0) & (r.path[:, 0] < 13.5)
    # the car (y <= 0.2) needs half the width plus margin of clearance
    assert r.path[alongside, 1].min() >= 0.2 + SETTINGS.inflation_radius_m
    assert_free(r, s.bev)


@pytest.mark.parametrize("space", ["dubins", "se2"])
def test_other_state_spaces(space):
    settings = PlannerSettings(state_space=space)
    s = SCENARIOS["4way-left"]
    r = plan(s.bev, s.goal_xy, settings=settings)
    assert r.status == "exact", r.reason
    assert_free(r, s.bev, settings)
    assert reverse_length(r.path) == pytest.approx(0.0, abs=1e-6)
    # yaw is the direction of travel for every space
    d = np.diff(r.path[:, :2], axis=0)
    travel = np.arctan2(d[:, 1], d[:, 0])
    err = np.abs((travel - r.path[1:, 2] + np.pi) % (2 * np.pi) - np.pi)
    assert np.median(err) < 0.05


def test_goal_in_a_building_is_projected_and_recorded():
    s = SCENARIOS["straight"]
    goal = (15.0, -8.0)  # in the building row right of the road
    r = plan(s.bev, goal)
    assert r.status == "exact"
    assert any("goal moved" in n for n in r.notes)
    fs = free_space(s.bev, SETTINGS)
    assert fs.is_free(np.array([r.goal_xy]), coarse=True).all()
    assert r.goal_xy[1] > -1.0 and abs(r.goal_xy[0] - 15.0) < 0.5  # to the near edge of the drivable band
    assert_free(r, s.bev)


def test_goal_outside_the_bev_is_projected():
    s = SCENARIOS["straight"]
    r = plan(s.bev, (60.0, 0.0))
    assert r.status == "exact" and any("goal moved" in n for n in r.notes)
    assert 24.0 < r.goal_xy[0] < 26.2


def test_goal_behind_a_wall_goes_to_the_reachable_side():
    bev = S.straight()
    x, _ = S.cell_centres()
    bev[(x > 12.0) & (x < 14.0)] = CHANNEL_INDEX["building"]  # the road is closed by a wall
    r = plan(bev, (20.0, 0.0))
    assert r.ok
    assert r.path[:, 0].max() < 12.0 - SETTINGS.inflation_radius_m
    assert r.goal_xy[0] < 12.0
    assert_free(r, bev)


def test_no_exact_solution_gives_a_recorded_safe_fallback():
    s = SCENARIOS["T-right"]
    settings = PlannerSettings(try_direct=False, max_iterations=3, restarts=1, goal_bias=0.0,
                               repair_approximate=False)
    r = plan(s.bev, s.goal_xy, settings=settings)
    assert r.status == "fallback"
    assert r.method in ("approximate-prefix", "creep")
    assert "no exact solution" in r.reason
    assert r.length_m >= settings.min_fallback_m
    assert_free(r, s.bev, settings)


def test_approximate_path_is_repaired_to_an_exact_one():
    s = SCENARIOS["T-right"]
    settings = PlannerSettings(try_direct=False, max_iterations=3, restarts=1, goal_bias=0.0)
    r = plan(s.bev, s.goal_xy, settings=settings)
    assert r.status == "exact" and any("joined its path to the goal" in n for n in r.notes)
    assert_free(r, s.bev, settings)


def test_creep_stops_before_an_obstacle():
    bev = S.straight()
    x, y = S.cell_centres()
    bev[(x > 4.0) & (x < 6.0) & (y < 4.0)] = CHANNEL_INDEX["vehicle"]  # blocks the lane, gap only far left
    settings = PlannerSettings(try_direct=False, max_iterations=1, restarts=1, goal_bias=0.0, creep_m=10.0,
                               repair_approximate=False)
    r = plan(bev, (20.0, 0.0), settings=settings)
    assert r.status == "fallback", r.reason
    assert r.path[:, 0].max() <= 4.125 - settings.inflation_radius_m  # the first blocked cell starts at 4.125
    assert r.path[:, 0].max() > 4.125 - settings.inflation_radius_m - 0.5  # ... and it does get close
    assert_free(r, bev, settings)


def test_enclosed_start_fails_without_a_path():
    bev = np.full((128, 128), CHANNEL_INDEX["building"], np.uint8)
    r = plan(bev, (10.0, 0.0))
    assert r.status == "failed" and not r.ok
    assert r.path.shape == (1, 3) and r.length_m == 0.0
    assert "enclosed" in r.reason


def test_start_close_to_a_kerb_is_cleared_and_can_leave():
    bev = S.straight()
    _, y = S.cell_centres()
    bev[y < -1.1] = CHANNEL_INDEX["unlabelled"]  # the right kerb 1.125 m from the ego centre (inflation 1.0)
    fs = free_space(bev, SETTINGS)
    assert fs.cleared_cells > 0
    r = plan(bev, (20.0, 2.0))
    assert r.ok
    assert any("footprint" in n for n in r.notes)
    assert r.status == "exact" and r.path[-1, 1] > 1.5  # it moved away from the kerb
    assert_free(r, bev)


def test_no_clearing_in_the_normal_case():
    assert free_space(S.straight(), SETTINGS).cleared_cells == 0


def test_inflation_width_on_a_straight_road():
    s = PlannerSettings(plan_resolution_m=0.25)
    bev = S.straight()
    fs = free_space(bev, s)
    _, y = S.cell_centres()
    road_y = y[50][bev[50] == CHANNEL_INDEX["road"]]
    edge_lo, edge_hi = road_y.min() - 0.125, road_y.max() + 0.125  # drivable band, cell edges
    free_y = y[50][fs.fine[50]]
    assert free_y.min() - 0.125 >= edge_lo + s.inflation_radius_m
    assert free_y.max() + 0.125 <= edge_hi - s.inflation_radius_m
    # and not much more conservative than needed (one cell diagonal at most)
    assert free_y.min() - 0.125 <= edge_lo + s.inflation_radius_m + 0.36
    # the coarse grid is never more permissive than the fine grid
    fs2 = free_space(bev, SETTINGS)
    rr, cc = np.nonzero(fs2.coarse)
    for dx in (-0.24, 0.0, 0.24):
        for dy in (-0.24, 0.0, 0.24):
            assert fs2.is_free(fs2.rowcol_to_xy(rr, cc, coarse=True) + (dx, dy)).all()


def test_unlabelled_is_not_drivable():
    bev = S.straight()
    bev[bev == CHANNEL_INDEX["road"]] = CHANNEL_INDEX["unlabelled"]
    bev[100:108, 62:66] = CHANNEL_INDEX["road"]  # a tiny patch under the ego
    r = plan(bev, (20.0, 0.0))
    assert r.path[:, 0].max() < 2.0


def test_zero_distance_goal():
    r = plan(S.straight(), (0.1, 0.0))
    assert r.status == "exact" and r.method == "start" and r.path.shape == (1, 3)


def test_custom_spec():
    spec = BevSpec(resolution=0.5, rows=64, cols=64, ego_row=52, ego_col=32)
    bev = S.straight(spec)
    r = plan(bev, (18.0, 0.0), spec=spec)
    assert r.status == "exact"
    fs = free_space(bev, PlannerSettings(), spec)
    assert fs.factor == 1
    assert fs.is_free(r.path[:, :2]).all()
    with pytest.raises(PlanningError, match=r"BEV shape \(64, 64\) does not match its BevSpec \(128, 128\)"):
        plan(bev, (18.0, 0.0))


def test_free_space_uses_bevspec_cells():
    spec = BevSpec()
    fs = free_space(S.straight(), SETTINGS, spec)
    pts = np.array([[0.01, 0.01], [-0.01, -0.01], [10.3, -2.2], [25.9, 15.9]])
    r, c = fs.xy_to_rowcol(pts)
    np.testing.assert_array_equal(np.stack([r, c], 1), spec.ego_xy_to_rowcol(pts))
    np.testing.assert_allclose(fs.rowcol_to_xy(r, c), spec.rowcol_to_ego_xy(np.stack([r, c], 1)))
    # coarse cell centres are the centres of their 2 x 2 blocks
    rr, cc = np.array([52, 0]), np.array([32, 63])
    blocks = [spec.rowcol_to_ego_xy(np.array([[2 * a + i, 2 * b + j] for i in (0, 1) for j in (0, 1)])).mean(0)
              for a, b in zip(rr, cc)]
    np.testing.assert_allclose(fs.rowcol_to_xy(rr, cc, coarse=True), blocks)


# ---- advance_along ----

def test_advance_along_interpolates_and_clamps():
    p = np.array([[0, 0, 0], [1, 0, 0], [1, 1, math.pi / 2], [1, 1, math.pi / 2]], float)
    assert advance_along(p, 0.5) == pytest.approx((0.5, 0.0, 0.0))
    assert advance_along(p, 1.5) == pytest.approx((1.0, 0.5, math.pi / 2))
    assert advance_along(p, 10.0) == pytest.approx((1.0, 1.0, math.pi / 2))
    assert advance_along(p, 0.0) == pytest.approx((0.0, 0.0, 0.0))
    assert advance_along(p[:1], 3.0) == pytest.approx((0.0, 0.0, 0.0))


def test_advance_along_reverse_segment_keeps_the_heading():
    p = np.array([[0, 0, 0], [-1, 0, 0], [-2, 0, 0]], float)  # driving backwards, facing +x
    x, y, yaw = advance_along(p, 1.5)
    assert (x, y) == pytest.approx((-1.5, 0.0)) and yaw == pytest.approx(0.0, abs=1e-9)


def test_advance_along_a_planned_curve_matches_the_path_heading():
    s = SCENARIOS["curve"]
    r = plan(s.bev, s.goal_xy)
    for arc in (2.0, 7.5, 15.0):
        x, y, yaw = advance_along(r.path, arc)
        i = int(np.argmin(np.hypot(r.path[:, 0] - x, r.path[:, 1] - y)))
        assert yaw == pytest.approx(r.path[i, 2], abs=0.05)
    assert advance_along(r.path, 1e3)[:2] == pytest.approx(tuple(r.path[-1, :2]))


# ---- input checks ----

def test_settings_are_strict():
    with pytest.raises(ValidationError):
        PlannerSettings(turning_raduis_m=4.0)
    with pytest.raises(ValidationError, match="check_step_m"):
        PlannerSettings(check_step_m=1.0, plan_resolution_m=0.5)
    with pytest.raises(ValidationError):
        PlannerSettings(state_space="hybrid-a*")
    assert PlannerSettings.model_validate(PlannerSettings().model_dump()) == PlannerSettings()


@pytest.mark.parametrize("bev, message", [
    (np.zeros((9, 128, 128), np.uint8), r"shape \(H, W\), got array of shape \(9, 128, 128\).*argmax"),
    (np.zeros((128, 128), np.float32), "integer dtype"),
    (np.full((128, 128), 9, np.uint8), "channel indices 0..8"),
])
def test_bad_bev_is_rejected(bev, message):
    with pytest.raises(PlanningError, match=message):
        plan(bev, (10.0, 0.0))


def test_bad_goal_and_grid_are_rejected():
    bev = S.straight()
    with pytest.raises(PlanningError, match=r"goal_xy_ego with shape \(2,\)"):
        plan(bev, (1.0, 2.0, 3.0))
    with pytest.raises(PlanningError, match="finite"):
        plan(bev, (math.nan, 0.0))
    with pytest.raises(PlanningError, match="whole multiple"):
        plan(bev, (10.0, 0.0), settings=PlannerSettings(plan_resolution_m=0.6))
    with pytest.raises(PlanningError, match="not inside the BEV"):
        plan(bev, (10.0, 0.0), spec=BevSpec(ego_row=128))
    with pytest.raises(PlanningError, match="must be a kitti_lang.bev.BevSpec"):
        plan(bev, (10.0, 0.0), spec=object())
    with pytest.raises(PlanningError, match="arc_length_m"):
        advance_along(np.zeros((2, 3)), -1.0)
    with pytest.raises(PlanningError, match=r"shape \(M, 3\)"):
        advance_along(np.zeros((4, 2)), 1.0)


@pytest.mark.parametrize("k", [0, 1, 3, 24])
def test_disc_closing_matches_scipy_binary_closing(k):
    from scipy import ndimage

    from kitti_lang.planning.grid import disc_closing

    rng = np.random.default_rng(k)
    for density in (0.0, 0.3, 0.7, 0.95, 1.0):
        mask = rng.random((128, 128)) < density
        mask[40:60, :] = True  # a road band with holes around it
        if density == 0.0:
            mask[:] = False
        if density == 1.0:
            mask[:] = True
        yy, xx = np.mgrid[-k:k + 1, -k:k + 1]
        want = ndimage.binary_closing(mask, structure=(xx * xx + yy * yy) <= k * k) if k else mask
        assert np.array_equal(disc_closing(mask, k), want)
