"""Realism profiles: clean stays what it was (keys, records), kitti and kitti-random are selectable,
recorded, seeded, and their sensor effects and moving objects do what they claim."""

from __future__ import annotations

import json

import numpy as np
import pytest

from kitti_lang.errors import ConfigError
from kitti_lang.synth.build import _town_settings, build_town, town_key, twin_key
from kitti_lang.synth.lidar import LidarSimulator, LidarSpec
from kitti_lang.synth.profiles import RANDOM_RANGES, resolve_profile_name, town_profile, twin_profile
from kitti_lang.synth.scenery import MOVING_CAR, MOVING_PERSON, ScenerySettings, settings_record
from kitti_lang.synth.town import TownSettings

from tests.test_synth_lidar import _box_world


@pytest.fixture(autouse=True)
def _no_profile_env(monkeypatch):
    monkeypatch.delenv("KITTI_LANG_PROFILE", raising=False)


def test_clean_cache_keys_are_pinned():
    # the keys of the cached clean worlds: synth-1's were a33c12a74b7c0b1a (twin 00) and 248a2a42c4f109cc (town1);
    # synth-2 changed only GENERATOR_VERSION for clean (its scans and labels are synth-1's bytes)
    assert twin_key("00", 10, 0, "clean") == "b48852777dbf4055"
    assert twin_key("00", 10, 0) == twin_key("00", 10, 0, "kitti")  # the twins' default: sequences.yaml twin_profile
    assert town_key("town1", _town_settings("town1")) == "b41769e75d78a681"
    assert "seed_salt" not in settings_record(ScenerySettings())
    assert settings_record(ScenerySettings(seed_salt=5))["seed_salt"] == 5


@pytest.mark.parametrize("profile", ["clean", "kitti"])
def test_cache_keys_include_the_generator_version(monkeypatch, profile):
    # a code-only change of the generator is keyed by GENERATOR_VERSION alone (settings are keyed by value)
    from kitti_lang.synth import build

    town = _town_settings("town1")
    before = twin_key("00", 10, 0, profile), twin_key("04", 10, 0, profile), town_key("town1", town, profile)
    monkeypatch.setattr(build, "GENERATOR_VERSION", "synth-test-bump")
    after = twin_key("00", 10, 0, profile), twin_key("04", 10, 0, profile), town_key("town1", town, profile)
    assert all(a != b for a, b in zip(before, after))
    assert build._identity("twin", "00", 0, 1, [0], {})["generator"] == "synth-test-bump"


def test_kitti_profiles_have_their_own_keys_and_street_types():
    keys = {twin_key("00", 10, 0, p) for p in ("clean", "kitti", "kitti-random")}
    assert len(keys) == 3
    assert town_key("town1", _town_settings("town1"), "kitti") != town_key("town1", _town_settings("town1"))
    assert twin_profile("kitti", "00").street == "residential"
    assert twin_profile("kitti", "01").street == "motorway"
    assert twin_profile("kitti", "09").street == "country"
    res, mot = twin_profile("kitti", "05"), twin_profile("kitti", "01")
    assert res.twin.parking_share > 0.9 and mot.twin.parking_share == 0.0
    assert res.lidar.body_blind is not None and len(res.lidar.elevations()) == 64


def test_kitti_random_draws_per_world_within_ranges():
    a, b, a2 = town_profile("kitti-random", 13), town_profile("kitti-random", 25), town_profile("kitti-random", 13)
    assert a.drawn == a2.drawn and a.drawn != b.drawn
    for k, (lo, hi) in RANDOM_RANGES.items():
        assert lo <= a.drawn[k] <= hi
    assert a.scenery.parking_occupancy == a.drawn["scenery.parking_occupancy"]
    assert a.lidar.dropout == a.drawn["lidar.dropout"]
    assert a.town_overrides()["lane_width"] == a.drawn["twin.lane_width"]


def test_profile_name_resolution(monkeypatch):
    assert resolve_profile_name(None) == "clean"  # sequences.yaml synthetic_profile (the towns)
    assert resolve_profile_name(None, kind="twin") == "kitti"  # sequences.yaml twin_profile
    assert twin_profile(None, "00").name == "kitti" and town_profile(None, 1).name == "clean"
    monkeypatch.setenv("KITTI_LANG_PROFILE", "clean")
    assert resolve_profile_name(None, kind="twin") == "clean" and twin_profile(None, "00").is_clean
    monkeypatch.setenv("KITTI_LANG_PROFILE", "kitti")
    assert resolve_profile_name(None) == "kitti"
    assert resolve_profile_name("clean") == "clean"
    with pytest.raises(ConfigError, match=r"--profile: unknown realism profile 'kity'"):
        resolve_profile_name("kity")
    monkeypatch.setenv("KITTI_LANG_PROFILE", "nope")
    with pytest.raises(ConfigError, match=r"\$KITTI_LANG_PROFILE"):
        resolve_profile_name(None)


def test_sensor_effects_blind_spot_reflectance_unlabelled():
    clean = LidarSimulator(_box_world())
    spec = LidarSpec(**twin_profile("kitti", "00").lidar.model_dump())
    kitti = LidarSimulator(_box_world(), spec)
    pose = np.eye(4)
    pc, lc = clean.scan(pose, 3)
    pk, lk = kitti.scan(pose, 3)
    # the car body hides the ground near the car, most behind it (x_min -2.1 m vs x_max 1.9 m)
    rc, rk = np.hypot(pc[:, 0], pc[:, 1]), np.hypot(pk[:, 0], pk[:, 1])
    behind_c, behind_k = (pc[:, 0] < 0) & (np.abs(pc[:, 1]) < 1), (pk[:, 0] < 0) & (np.abs(pk[:, 1]) < 1)
    assert rk[behind_k].min() > 4.2 > rc[behind_c].min()
    # KITTI's zero reflectance: ~10 % on near asphalt, most of the road beyond 35 m, little on walls
    road_k = (np.abs(pk[:, 1]) < 3.5) & (pk[:, 2] < -1.5)
    near, far = road_k & (rk < 15), road_k & (rk > 40)
    assert np.mean(pk[near, 3] == 0) == pytest.approx(0.104, abs=0.04)
    assert np.mean(pk[far, 3] == 0) > 0.8
    assert np.mean(pk[pk[:, 0] > 19.5, 3] == 0) < 0.08  # the wall at 20-36 m (2 % near, a little more far)
    assert np.mean(pc[:, 3] == 0) < 0.03
    assert np.mean(lk == 0) == pytest.approx(0.015, abs=0.006) and not (lc == 0).any()
    # measured geometry: the lowest laser (-24.91 deg, 0.125 m above the origin) meets flat ground 4.0 m out
    side = np.abs(pk[:, 1]) > 2.5
    assert rk[side].min() == pytest.approx((1.73 + 0.125) / np.tan(np.radians(24.91)), abs=0.15)
    # a laser's returns come from its own height: on the wall at 20 m the upper block's rings sit 0.236 m higher
    # than its angle alone would put them, so tan(elevation) = tan(theta) + 0.236 / range
    wall = pk[:, 0] > 19.5
    el = np.degrees(np.arctan2(pk[wall, 2], np.hypot(pk[wall, 0], pk[wall, 1])))
    assert el.max() == pytest.approx(np.degrees(np.arctan(np.tan(np.radians(1.6)) + 0.236 / 20.0)), abs=0.1)


def test_label_jitter_moves_labels_only_at_boundaries():
    spec = LidarSpec(label_jitter=0.3)
    pk, lk = LidarSimulator(_box_world(), spec).scan(np.eye(4), 1)
    pc, lc = LidarSimulator(_box_world()).scan(np.eye(4), 1)
    assert np.array_equal(pk[:, :3], pc[:, :3])  # geometry unchanged (reflectance follows the class)
    differ = lk != lc
    assert 0 < differ.mean() < 0.1
    # the road is |y| < 4 m: every changed label lies within 5 sigma (1.5 m) of that boundary, most within 2 sigma
    dev = np.abs(np.abs(pk[differ, 1]) - 4.0)
    assert np.all(dev < 1.5) and np.mean(dev < 0.6) > 0.9


def test_kitti_town_has_moving_objects_the_database_drops(tmp_path):
    from kitti_lang.data.kitti import KittiSequence
    from kitti_lang.mapdb import MapDB, build_db
    from kitti_lang.sources import open_sequence

    build_town("small", tmp_path, TownSettings(seed=11, size_m=160), slice(0, 200, 50), workers=1, profile="kitti")
    info = json.loads((tmp_path / "sequences/small/synth.json").read_text())
    assert info["profile"]["name"] == "kitti" and info["profile"]["street"] == "residential"
    assert info["settings"]["town"]["lane_width"] == twin_profile("kitti", "00").twin.lane_width
    objs = info["world"]["objects"]
    assert objs.get("moving-car", 0) > 0 and objs.get("moving-person", 0) > 0
    seq = KittiSequence(tmp_path, "small")
    labels = np.concatenate([seq.labels(f)[0] for f in seq.frames])
    assert np.isin(labels, (MOVING_CAR, MOVING_PERSON)).any()
    _, src = open_sequence("small", tmp_path)
    assert src.kind == "town" and src.profile == "kitti" and src.as_dict()["profile"] == "kitti"
    assert "realism profile kitti" in src.describe()
    db = MapDB.open(build_db(seq, "gt", None, source_info=src, db_root=tmp_path / "db"))
    _, cls, *_ = db.points_world()
    assert not np.isin(cls, (MOVING_CAR, MOVING_PERSON)).any()
    assert {10, 40, 50} <= set(np.unique(cls).tolist())  # parked cars, road, buildings stay


def test_fit_path_heights_makes_passes_agree_and_follows_the_drive():
    from kitti_lang.synth.scenery import fit_path_heights

    x = np.arange(0.0, 100.0, 2.0)
    rng = np.random.default_rng(0)
    # one street (2 % up) driven twice, out and back after a 314 m loop over a hill (no kinks); the recorded
    # z drifts 0.8 m over the loop
    a = np.linspace(np.pi, 3 * np.pi, 158)[1:-1]
    t = (a - np.pi) / (2 * np.pi)
    loop = np.c_[148 + 50 * np.cos(a), 0.25 + 50 * np.sin(a), 1.96 + 0.8 * t + 1.745 * np.sin(np.pi * t)]
    P = np.concatenate([np.c_[x, 0 * x, 0.02 * x], loop, np.c_[x[::-1], 0 * x + 0.5, 0.02 * x[::-1] + 0.8]])
    P[:, 2] += rng.normal(0, 0.05, len(P))
    z = fit_path_heights(P)
    n, m = len(x), len(loop)
    gap = np.abs(z[:n] - z[n + m:][::-1])
    assert gap.max() < 0.15 < 0.8 - 0.2  # the passes meet (recorded: 0.8 m apart)
    assert abs(np.polyfit(x, z[:n], 1)[0] - 0.02) < 0.005  # the slope of the street is kept
    assert np.abs(np.diff(z[:n], 2)).max() < 0.02 < np.abs(np.diff(P[:n, 2], 2)).max()  # the noise is gone
    flat = np.c_[x, 0 * x, 0 * x + 3.0]
    assert np.allclose(fit_path_heights(flat), 3.0, atol=1e-6)  # a level drive stays where it was


def test_mount_pitch_levels_the_sensor_on_the_ground_then_pitches_it():
    from kitti_lang.synth.build import sensor_on_ground
    from kitti_lang.synth.scenery import SENSOR_HEIGHT, GroundModel

    ground = GroundModel(-50.0, -50.0, 4.0, np.full((30, 30), 0.3) + 0.01 * np.arange(30)[None, :] * 4.0)  # 1 % up in +x
    T = np.tile(np.eye(4), (3, 1, 1))
    T[:, 0, 3] = [0.0, 5.0, 10.0]
    T[:, :3, :3] = np.array([[np.cos(0.05), 0, np.sin(0.05)], [0, 1, 0], [-np.sin(0.05), 0, np.cos(0.05)]])  # 2.9 deg nose down
    same, _ = sensor_on_ground(T, ground)
    assert np.allclose(same[:, :3, :3], T[:, :3, :3])  # None: the pose's orientation (clean)
    out, shift = sensor_on_ground(T, ground, 0.5)
    slope = out[:, 2, 0] / np.hypot(out[:, 0, 0], out[:, 1, 0])
    assert np.allclose(slope, np.tan(np.arctan(0.01) - np.radians(0.5)), atol=2e-4)  # the road's slope, 0.5 deg nose down
    foot = out[:, :3, 3] - SENSOR_HEIGHT * out[:, :3, 2]
    assert np.allclose(foot[:, 2], ground.height(foot[:, :2]), atol=0.01)
    assert np.allclose(shift, out[:, 2, 3] - T[:, 2, 3])
    for M in out[:, :3, :3]:
        assert np.allclose(M.T @ M, np.eye(3), atol=1e-9)


def _straight_street_world(shift):
    from kitti_lang.synth.scenery import GroundModel, build_world
    from kitti_lang.truth.roadgraph import Node, Road, RoadGraph

    nodes = {0: Node(0, 0.0, 0.0, False, False, "end"), 1: Node(1, 120.0, 0.0, False, False, "end")}
    roads = {1: Road(1, 0, 1, np.linspace([0, 0], [120, 0], 13), width=7.0, lanes=2, lane_width=3.5, parking=(True, True),
                     sidewalk=2.0)}
    st = ScenerySettings(parking_occupancy=1.0, parked_car_shift=shift)
    return build_world(RoadGraph(nodes, roads), GroundModel(-200, -200, 10.0, np.zeros((41, 41))), st, 3)


def _car_offsets(world) -> np.ndarray:
    from kitti_lang.synth.scenery import CAR

    m = world.objects[CAR]
    return np.array([np.abs(m.V[m.F[m.inst == i]].reshape(-1, 3)[:, 1].mean()) for i in np.unique(m.inst)])


def test_parked_car_shift_spreads_cars_towards_the_kerb_with_its_own_draws():
    from kitti_lang.truth.roadgraph import PARKING_WIDTH

    middle = 7.0 / 2 + PARKING_WIDTH / 2
    off0, same, shifted = (_straight_street_world(s) for s in (None, (0.0, 0.0), (0.0, 0.5)))
    assert np.allclose(_car_offsets(off0), middle, atol=0.02)  # clean: every car in the middle of its lane
    # the shift has its own generator: with a zero range the world is the unshifted one, mesh for mesh
    for c, m in off0.objects.items():
        assert np.array_equal(m.V, same.objects[c].V) and np.array_equal(m.F, same.objects[c].F)
    d = _car_offsets(shifted) - middle
    assert len(d) > 20 and d.min() > -0.02 and d.max() < 0.52 and d.std() > 0.1 and 0.15 < d.mean() < 0.35
    # the KITTI-like profile spreads every street's cars; residential streets (00: calibrated on the lateral
    # clearance of the real drive's parked cars over frames 0-100) towards the kerb
    assert twin_profile("kitti", "00").scenery.parked_car_shift == (0.0, 0.5)
    assert twin_profile("kitti", "09").scenery.parked_car_shift == (-0.15, 0.15)
    assert twin_profile("clean", "00").scenery.parked_car_shift is None


def test_kitti_reflectance_real_quantiles_and_specular_cars():
    from kitti_lang.synth.lidar import KITTI_REFLECTANCE_QUANTILES, KITTI_QUANTILE_P
    from kitti_lang.synth.scenery import BUILDING, CAR

    world = _box_world()
    world.objects[CAR] = world.objects.pop(BUILDING)  # the wall across x = 20 m is a car's flank: specular paint
    world.objects[CAR].inst[:] = 1
    spec = LidarSpec(**twin_profile("kitti", "00").lidar.model_dump())
    pk, lk = LidarSimulator(world, spec).scan(np.eye(4), 5)
    rk = np.linalg.norm(pk[:, :3], axis=1)
    # non-zero road reflectance follows the real quantiles (with the model's dimming), not a normal of the same mean
    road = ((lk & 0xFFFF) == 40) & (rk < 15) & (pk[:, 3] > 0)
    v = pk[road, 3] / (1 - 0.25 / 120 * rk[road])
    q = np.quantile(v, [0.25, 0.5, 0.75])
    want = np.interp([0.25, 0.5, 0.75], KITTI_QUANTILE_P, KITTI_REFLECTANCE_QUANTILES[40])
    assert np.allclose(q, want, atol=0.01)  # a normal (0.246, 0.085) would give a median of 0.246, not 0.273
    # cars: 32 % zeros where the beam meets the paint square on, more and more at grazing incidence (real 00)
    car = (lk & 0xFFFF) == CAR
    cos = pk[:, 0] / rk  # the flank's normal is +x: |cos| of the incidence = x / range
    square, grazing = car & (cos > 0.97) & (rk < 25), car & (cos < 0.7)
    assert square.sum() > 500 and grazing.sum() > 500
    z_square, z_grazing = np.mean(pk[square, 3] == 0), np.mean(pk[grazing, 3] == 0)
    assert z_square == pytest.approx(0.32, abs=0.04)  # the flat share (and clipped normal) of before gave 0.56
    assert z_grazing > z_square + 0.06
