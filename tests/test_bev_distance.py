"""kitti_lang.bev.distance: the OpenCV distance transform gives scipy's numbers bit for bit; the predictor's
reuse of a BEV's encoding gives the numbers of a fresh forward."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from kitti_lang.bev.distance import edt, edt_squared, edt_within


def _masks(rng):
    yield np.zeros((7, 9), bool)
    yield np.ones((7, 9), bool)  # no background: scipy's own answer
    one = np.ones((128, 128), bool)
    one[3, 120] = False
    yield one
    yield np.ones((1, 40), bool) & (np.arange(40) != 17)[None]
    yield (np.arange(50) % 7 != 0)[:, None] & np.ones((1, 3), bool)
    for _ in range(60):
        h, w = rng.integers(1, 200, 2)
        if rng.random() < 0.5:
            m = rng.random((h, w)) < rng.uniform(0.01, 0.99)
        else:  # blobs: long distances, many ties
            m = ndimage.binary_dilation(rng.random((h, w)) < 0.005, iterations=int(rng.integers(1, 15)))
            m = ~m if rng.random() < 0.5 else m
        yield m


def test_edt_is_scipys_distance_transform_bit_for_bit():
    rng = np.random.default_rng(7)
    for m in _masks(rng):
        want = ndimage.distance_transform_edt(m)
        got = edt(m)
        assert got.dtype == want.dtype == np.float64 and got.shape == want.shape
        assert np.array_equal(got, want), m.shape
        if not m.all():
            assert np.array_equal(edt_squared(m), np.rint(want ** 2))
            assert np.array_equal(np.sqrt(edt_squared(m)), want)


def test_edt_within_is_the_threshold_of_scipys_distances():
    rng = np.random.default_rng(11)
    for m in _masks(rng):
        want = ndimage.distance_transform_edt(m)
        for k in (0, 1, 2, 3, 5, 24, 60):
            assert np.array_equal(edt_within(m, k), want <= k), (m.shape, k)


def test_edt_accepts_non_bool_masks_like_scipy():
    m = np.array([[0, 2, 3], [1, 1, 0], [5, 5, 5]], np.uint8)
    assert np.array_equal(edt(m), ndimage.distance_transform_edt(m))


@pytest.mark.parametrize("k", [2, 5, 8, 9])
def test_disc_closing_small_and_large_discs_match_scipy(k):
    from kitti_lang.planning.grid import disc_closing

    rng = np.random.default_rng(k)
    yy, xx = np.mgrid[-k:k + 1, -k:k + 1]
    disc = (xx * xx + yy * yy) <= k * k
    for shape in ((128, 128), (1, 30), (31, 7)):
        for density in (0.05, 0.5, 0.9):
            m = rng.random(shape) < density
            assert np.array_equal(disc_closing(m, k), ndimage.binary_closing(m, structure=disc)), (shape, density)


@pytest.mark.parametrize("model", ["cnn-d", "ed", "ed-nosem"])
def test_predictions_on_one_bev_are_those_of_a_fresh_predictor(model):
    """The replay asks for several tokens on one BEV (the encoding is reused): every answer equals that of a
    predictor that never saw the BEV before, and a different BEV is encoded afresh."""
    from kitti_lang.waypoint import WaypointPredictor

    p = WaypointPredictor.load(model)
    rng = np.random.default_rng(3)
    kind = p.input_kind
    shape = p.spec.shape

    def bev():
        if kind == "semantic":
            img = np.full(shape, 7, np.uint8)  # road, with clutter
            img[rng.random(shape) < 0.3] = rng.integers(0, 9)
            return img
        occupied = rng.random(shape) < 0.2
        return np.stack([~occupied & (rng.random(shape) < 0.6), occupied]).astype(np.uint8)

    def same(a, b):
        return np.array_equal(a.waypoint_ego, b.waypoint_ego) and np.array_equal(a.sigma, b.sigma) and a.scene == b.scene

    a, b = bev(), bev()
    for tok in ("L", "NR"):
        got = [p.predict(a, tok), *p.predict_tokens(a, ["L", "NL", "R", "NR"]), p.predict(a, "R"), p.predict(b, tok)]
        fresh = WaypointPredictor.load(model)
        want0 = fresh.predict(a, tok)
        want_alts = WaypointPredictor.load(model).predict_tokens(a, ["L", "NL", "R", "NR"])
        want_r = WaypointPredictor.load(model).predict(a, "R")
        want_b = WaypointPredictor.load(model).predict(b, tok)
        assert same(got[0], want0)
        assert all(same(g, w) for g, w in zip(got[1:5], want_alts))
        assert same(got[5], want_r) and same(got[6], want_b)


def _free_space_reference(bev, settings, spec):
    """free_space as first written: scipy distance transforms, the blind-circle closing on the whole BEV."""
    import math

    from kitti_lang.data.labels import CHANNEL_INDEX
    from kitti_lang.planning.grid import _start_block, drivable_mask

    def _min_pool(fine, factor):
        h, w = fine.shape
        hp, wp = -(-h // factor), -(-w // factor)
        pad = np.zeros((hp * factor, wp * factor), bool)
        pad[:h, :w] = fine
        return pad.reshape(hp, factor, wp, factor).all(axis=(1, 3))

    def closing(mask, k):
        if k <= 0:
            return mask.copy()
        if not mask.any():
            return np.zeros_like(mask)
        dil = ndimage.distance_transform_edt(~mask) <= k if not mask.all() else np.ones_like(mask)
        p = k + 2
        return (ndimage.distance_transform_edt(np.pad(dil, p, constant_values=False)) > k)[p:-p, p:-p]

    drive = drivable_mask(bev)
    h, w = drive.shape
    res = spec.resolution
    k = int(round(settings.fill_holes_m / res))
    if k > 0 and drive.any():
        unl = bev == CHANNEL_INDEX["unlabelled"]
        drive = drive | (closing(drive, k) & unl)
        kb = int(round(settings.blind_radius_m / res))
        if kb > k:
            rc = spec.ego_xy_to_rowcol_f(np.zeros(2))
            rr, cc = np.ogrid[:h, :w]
            near = (rr + 0.5 - rc[0]) ** 2 + (cc + 0.5 - rc[1]) ** 2 <= kb * kb
            drive = drive | (closing(drive, kb) & unl & near)
    factor = int(round(settings.plan_resolution_m / res))
    dist = np.full(drive.shape, np.inf) if drive.all() else ndimage.distance_transform_edt(drive) * res
    fine = dist >= settings.inflation_radius_m + math.sqrt(2.0) * res
    rows, cols = _start_block(spec, factor)
    if not fine[rows, cols].all():
        centres = spec.cell_centres_ego()
        footprint = (np.abs(centres[..., 0]) <= 0.5 * settings.car_length_m) & \
            (np.abs(centres[..., 1]) <= 0.5 * settings.car_width_m)
        clear = footprint & drive & (dist >= dist[rows, cols].min() - 1e-9)
        clear[rows, cols] = True
        fine = fine | clear
    return fine, _min_pool(fine, factor), dist


@pytest.mark.parametrize("blind", [6.0, 2.0, 0.0])
def test_free_space_is_that_of_the_reference_implementation(blind):
    """Every grid and distance of free_space equals the first implementation's (scipy transforms, whole-BEV
    closings), on road-like BEVs with holes, kerbs, obstacles and unlabelled patches."""
    from kitti_lang.bev import BevSpec
    from kitti_lang.data.labels import CHANNEL_INDEX
    from kitti_lang.planning import PlannerSettings, free_space

    spec = BevSpec()
    st = PlannerSettings(preferred_clearance_m=3.0, blind_radius_m=blind)
    rng = np.random.default_rng(int(blind * 10))
    road, unl = CHANNEL_INDEX["road"], CHANNEL_INDEX["unlabelled"]
    for t in range(40):
        bev = np.full(spec.shape, CHANNEL_INDEX["building"], np.uint8)
        c0 = int(rng.integers(40, 70))
        bev[:, c0:c0 + int(rng.integers(8, 40))] = road
        r0 = int(rng.integers(10, 90))
        bev[r0:r0 + int(rng.integers(8, 30)), :] = road
        holes = rng.random(spec.shape) < rng.uniform(0.0, 0.4)
        bev[holes & (bev == road)] = unl
        if t % 3 == 0:
            bev[95:115, 55:75] = unl  # the unseen patch around the pose
        if t % 5 == 0:
            bev[rng.integers(0, 128, 30), rng.integers(0, 128, 30)] = CHANNEL_INDEX["vehicle"]
        fs = free_space(bev, st, spec)
        fine, coarse, dist = _free_space_reference(bev, st, spec)
        assert np.array_equal(fs.fine, fine) and np.array_equal(fs.coarse, coarse)
        assert np.array_equal(fs.clearance, dist)


def test_road_snapping_is_that_of_scipys_feature_transform():
    """RoadSnapper picks the nearest road cell itself when only one is nearest: the same waypoint as the scipy
    feature transform it used before, on road-like BEVs and waypoints on and off the road."""
    from kitti_lang.bev import BevSpec
    from kitti_lang.data.labels import CHANNEL_INDEX
    from kitti_lang.waypoint.snap import DRIVABLE, RoadSnapper, SnapSettings

    def reference(img, wp, spec, st):
        road = np.isin(img, DRIVABLE)
        ok = ndimage.distance_transform_edt(road) * spec.resolution >= st.inset_m
        rc = spec.ego_xy_to_rowcol(np.asarray(wp, np.float64).reshape(1, 2))
        if not spec.in_grid(rc)[0] or not ok.any():
            return np.asarray(wp, np.float64)
        r, c = int(rc[0, 0]), int(rc[0, 1])
        if ok[r, c]:
            return np.asarray(wp, np.float64)
        d, (ir, ic) = ndimage.distance_transform_edt(~ok, return_indices=True)
        if d[r, c] * spec.resolution > st.max_m:
            return np.asarray(wp, np.float64)
        return spec.rowcol_to_ego_xy(np.array([[ir[r, c], ic[r, c]]]))[0].astype(np.float64)

    spec = BevSpec()
    rng = np.random.default_rng(5)
    n_moved = 0
    for t in range(60):
        img = np.full(spec.shape, CHANNEL_INDEX["vegetation"], np.uint8)
        c0 = int(rng.integers(30, 90))
        img[:, c0:c0 + int(rng.integers(6, 30))] = CHANNEL_INDEX["road"]
        r0 = int(rng.integers(5, 100))
        img[r0:r0 + int(rng.integers(6, 25)), :] = CHANNEL_INDEX["lane_marking"]
        img[rng.random(spec.shape) < 0.05] = CHANNEL_INDEX["unlabelled"]
        st = SnapSettings(inset_m=[0.25, 0.6][t % 2])
        snap = RoadSnapper(img, spec, st)
        for wp in rng.uniform([-8, -16], [30, 16], (30, 2)):
            got, want = snap(wp), reference(img, wp, spec, st)
            assert got.dtype == want.dtype and np.array_equal(got, want), (t, wp)
            n_moved += not np.array_equal(got, wp)
    assert n_moved > 100  # the test snaps many waypoints, not only keeps them


def test_ego_xy_to_rowcol_f_is_the_stacked_formula():
    from kitti_lang.bev import BevSpec

    s = BevSpec()
    rng = np.random.default_rng(0)
    for xy in [rng.normal(0, 20, sh) for sh in ((2,), (5, 2), (3, 4, 2), (7, 3), (0, 2))] + [[1.0, 2.0],
                                                                                          np.int64([[3, 4]])]:
        a = np.asarray(xy, np.float64)[..., :2]
        want = np.stack([s.ego_row - a[..., 0] / s.resolution, s.ego_col - a[..., 1] / s.resolution], -1)
        got = s.ego_xy_to_rowcol_f(xy)
        assert got.shape == want.shape and got.dtype == want.dtype and np.array_equal(got, want)
