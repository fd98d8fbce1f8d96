"""The realism measurement on real data: drive00 (101 real scans of KITTI 00, labels for 0-2) against itself,
against a distorted copy, and against the clean twin of 00 at frames 0-2; the geometry-only database."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from kitti_lang.data.kitti import KittiSequence
from kitti_lang.errors import KittiLangError
from kitti_lang.eval.realism import (HDL64_ELEVATIONS, ScanSide, hist_distances, realism_summary, ring_of,
                                     rings_from_elevation_clusters, rings_from_order, twin_for_frames, w1_samples)
from kitti_lang.mapdb import MapDB, MapDBSettings, build_db

from tests.conftest import SHARED_KITTI

DRIVE00 = SHARED_KITTI / "drive00"
FRAMES = [0, 1, 2]

# The clean twin of 00 against drive00 at frames 0-2, measured at commit 46ccdef (rings: after the ring-order change) (the clean profile is
# byte-identical by rule, so these only move when the measurement changes). Bounds: the measured value
# with a small margin; a twin that gets *less* real fails.
CLEAN_00_FRAMES_0_2 = {
    "points_per_scan": 0.016, "range": 2.07, "rings": 0.093, "near_3m": 0.0005, "reflectance": 0.025,
    "class_points": 0.447, "single_scan_road_iou": 0.634, "single_scan_class_l1": 0.261, "map_bev_road_iou": 0.561,
    "map_bev_class_l1": 0.473, "occupancy_share_l1": 0.414,
}


@pytest.fixture(scope="module")
def real() -> KittiSequence:
    if not (DRIVE00 / "sequences" / "00" / "velodyne").is_dir():
        pytest.fail(f"real KITTI drive not found at {DRIVE00} (expected ../shared/kitti beside the repo)")
    return KittiSequence(DRIVE00, "00")


@pytest.fixture(scope="module")
def twin() -> KittiSequence:
    return KittiSequence(twin_for_frames("00", FRAMES, "clean"), "00")


@pytest.fixture(scope="module")
def clean(real, twin) -> dict:
    return realism_summary(real, twin, FRAMES)


def test_real_against_itself_is_zero(real, tmp_path):
    r = realism_summary(real, real, fast=True, db_root=tmp_path)
    assert r["frames"]["labelled"] == FRAMES and r["frames"]["scan"] == list(range(0, 101, 10))
    assert r["frames"]["occupancy"] == []  # fast: no geometry databases
    d = r["distances"]
    assert {"points_per_scan", "range", "rings", "near_3m", "reflectance", "class_points", "single_scan_road_iou",
            "single_scan_class_l1", "map_bev_road_iou", "map_bev_class_l1"} <= set(d)
    assert all(v == 0 for v in d.values()), {k: v for k, v in d.items() if v != 0}
    assert r["targets"]["single_scan_road_iou"] == {"value": 1.0, "target": ">= 0.6", "met": True}


def test_occupancy_measures_real_against_itself(real, tmp_path):
    r = realism_summary(real, real, range(0, 101, 25), labelled=[], occupancy=True, db_root=tmp_path)
    assert r["frames"]["occupancy"] == [0, 25, 50, 75, 100]
    occ = {m["measure"]: m for m in r["measures"] if m["group"] == "occupancy"}
    assert set(occ) == {"occupancy_iou_free", "occupancy_iou_occupied", "occupancy_share_l1"}
    assert all(m["distance"] == 0 for m in occ.values())
    assert 0.2 < occ["occupancy_iou_free"]["real"] < 0.8  # a real street: much free ground, some occupied


def _distorted_copy(real: KittiSequence, root, scale: float = 1.1, keep_every: int = 2):
    """drive00 frames 0-2 with every range stretched by ``scale`` and every ``keep_every``-th point kept."""
    seq = root / "sequences" / "00"
    (seq / "velodyne").mkdir(parents=True)
    (seq / "labels").mkdir()
    for name in ("calib.txt", "times.txt"):
        shutil.copy(real.seq_dir / name, seq / name)
    (root / "poses").mkdir()
    shutil.copy(real.root / "poses" / "00.txt", root / "poses" / "00.txt")
    for f in FRAMES:
        p = real.scan(f)[::keep_every].copy()
        p[:, :3] *= scale
        p.tofile(seq / "velodyne" / f"{f:06d}.bin")
        raw = np.fromfile(real.label_path(f), np.uint32)[::keep_every]
        raw.tofile(seq / "labels" / f"{f:06d}.label")
    return KittiSequence(root, "00")


def test_distortions_show_in_their_measures(real, tmp_path):
    other = _distorted_copy(real, tmp_path / "distorted")
    r = realism_summary(real, other, FRAMES, occupancy=False, db_root=tmp_path / "db")
    m = {x["measure"]: x for x in r["measures"]}
    assert m["points_per_scan"]["distance"] == pytest.approx(0.5, abs=0.002)  # half the points
    # ranges x 1.1: W1 = 0.1 x mean range; the histogram W1 matches scipy's on the raw samples
    rr = np.concatenate([np.linalg.norm(real.scan(f)[:, :3], axis=1) for f in FRAMES])
    ro = np.concatenate([np.linalg.norm(other.scan(f)[:, :3], axis=1) for f in FRAMES])
    assert m["range"]["distance"] == pytest.approx(w1_samples(rr, ro), abs=0.03)
    assert m["range"]["distance"] == pytest.approx(0.1 * rr.mean(), rel=0.05)
    assert m["reflectance"]["distance"] < 0.002  # untouched (every other point: the same distribution)
    assert m["class_points"]["distance"] < 0.01
    assert m["rings"]["distance"] < 0.02  # elevation angles do not change with range
    # the map stretched by 10 % about each sensor: the road moves, IoU drops below 1 but stays substantial
    assert 0.3 < r["targets"]["single_scan_road_iou"]["value"] < 0.95


def test_histogram_w1_and_ks_match_the_samples():
    rng = np.random.default_rng(0)
    a, b = rng.gamma(2.0, 6.0, 20000), rng.gamma(2.5, 5.0, 30000)
    ha, hb = ScanSide(), ScanSide()
    for side, x in ((ha, a), (hb, b)):
        pts = np.zeros((len(x), 4), np.float32)
        pts[:, 0] = x
        side.add(0, pts)
    d = hist_distances(ha.range_hist, hb.range_hist, 0.05, 20)
    from scipy.stats import ks_2samp

    assert d["w1"] == pytest.approx(w1_samples(a, b), abs=0.03)
    assert d["ks"] == pytest.approx(ks_2samp(a, b).statistic, abs=0.01)
    assert 0 < d["l1"] <= 2


def test_rings_from_elevation():
    el = np.radians(HDL64_ELEVATIONS)
    r = np.array([5.0, 20.0, 60.0])[:, None]
    pts = np.stack([(r * np.cos(el)).ravel(), np.zeros(3 * 64), (r * np.sin(el)).ravel()], 1)
    assert ring_of(pts).tolist() == list(range(64)) * 3
    assert ring_of(np.array([[10.0, 0.0, 5.0], [10.0, 0.0, -9.0]])).tolist() == [0, 63]  # beyond the ends
    seq = KittiSequence(DRIVE00, "00")
    real = seq.scan(0)
    counts = np.bincount(ring_of(real), minlength=64)
    assert (counts > 200).sum() >= 60  # a real HDL-64E scan: returns on (nearly) every ring
    # the elevation table is what the real scans' own ring order gives, and elevation binning agrees with it
    for f in (0, 50, 100):
        p = seq.scan(f)
        order = rings_from_order(p)
        assert order is not None
        el = np.degrees(np.arctan2(p[:, 2], np.hypot(p[:, 0], p[:, 1])))
        med = np.array([np.median(el[order == r]) for r in range(64)])
        assert np.abs(med - HDL64_ELEVATIONS).max() < 0.3, f
        # elevation binning of real returns is blurred by the lasers' offsets from the origin: a ring or so off
        assert np.abs(ring_of(p) - order).mean() < 1.5
        assert rings_from_elevation_clusters(p) is None  # no sharp clusters in a real scan
    # a simulated scan: the twin's elevation clusters are its lasers, the same rings as its point order
    twin = KittiSequence(twin_for_frames("00", FRAMES, "clean"), "00").scan(0)
    shuffled = twin[np.random.default_rng(0).permutation(len(twin))]
    assert rings_from_order(shuffled) is None
    by_cluster = rings_from_elevation_clusters(shuffled)
    order = rings_from_order(twin)
    assert by_cluster is not None and order is not None
    # (the order split sits at azimuth 0, the simulator's lasers start a few hundredths of a degree off it)
    assert np.abs(np.bincount(by_cluster, minlength=64) - np.bincount(order, minlength=64)).sum() < 1e-3 * len(twin)


def test_clean_twin_is_within_the_recorded_bounds(clean):
    d = clean["distances"]
    for name, bound in CLEAN_00_FRAMES_0_2.items():
        assert np.isfinite(d[name]) and 0 < d[name] <= bound + 1e-3, (name, d[name], bound)
    t = clean["targets"]
    assert 0.3 < t["single_scan_road_iou"]["value"] < 0.45 and not t["single_scan_road_iou"]["met"]
    assert not t["single_scan_class_l1"]["met"]
    # the issue's observation: the twin's map is far more vegetation than the real one
    m = {x["measure"]: x for x in clean["measures"]}
    assert m["map_bev_class_l1"]["shares_twin"]["vegetation"] > 2 * m["map_bev_class_l1"]["shares_real"]["vegetation"]
    # KITTI's scans and the twin's are stored ring by ring: every ring comes from the point order
    assert "real: 3 by point order; twin: 3 by point order" in m["rings"]["summary"]


def test_twin_for_frames_reuses_the_default_twins_scans(twin):
    """A scan depends only on the world and the frame: the twin at frames 0-2 is the default twin's world."""
    from kitti_lang.synth.build import ensure_twin  # noqa: F401  (documented contract, not rebuilt here)

    assert twin.frames.tolist() == FRAMES and all(twin.has_labels(f) for f in FRAMES)
    assert (twin.root / "sequences" / "00" / "synth.json").is_file()
    assert twin_for_frames("00", FRAMES, "clean") == twin.root  # cached
    with pytest.raises(KittiLangError, match="--profile 'nope'"):
        twin_for_frames("00", FRAMES, "nope")
    with pytest.raises(KittiLangError, match="evenly spaced"):
        twin_for_frames("00", [0, 1, 5], "clean")


def test_frames_missing_on_one_side_are_refused(real, twin):
    with pytest.raises(KittiLangError, match="frame 3 has no twin scan"):
        realism_summary(real, twin, [0, 3])


# ---- geometry-only database -------------------------------------------------------------------------------
def test_geometry_only_db_registers_unlabelled_frames(real, tmp_path):
    geo = MapDBSettings(unlabelled_frames="geometry")
    dbg = MapDB.open(build_db(real, "gt", list(range(0, 11)), geo, db_root=tmp_path))
    assert dbg.geometry_only and dbg.frames.tolist() == list(range(11))
    fr = dbg.meta["frames"]
    assert fr["geometry_only"] and fr["labels_not_read"] == 3 and fr["unlabelled_registered"] == 8
    _, cls, _ = dbg.points_world()
    assert set(np.unique(cls).tolist()) == {0}  # no label read: nothing semantic in the map
    with pytest.raises(KittiLangError, match="geometry-only database"):
        dbg.bev(*dbg.frame_pose2d(5))
    occ = dbg.occupancy(*dbg.frame_pose2d(5))
    assert occ.shape == (2, 128, 128) and occ[0].mean() > 0.2 and occ[1].mean() > 0.05
    # the default still skips unlabelled scans, and its occupancy at frame 0 is that of the same scans'
    # geometry (up to the moving objects and outliers the semantic map drops)
    dbs = MapDB.open(build_db(real, "gt", list(range(0, 11)), db_root=tmp_path))
    assert not dbs.geometry_only and dbs.frames.tolist() == FRAMES and dbs.meta["frames"]["unlabelled"] == 8
    dg3 = MapDB.open(build_db(real, "gt", FRAMES, geo, db_root=tmp_path))
    a, b = dg3.occupancy(*dg3.frame_pose2d(0)), dbs.occupancy(*dbs.frame_pose2d(0))
    for c in (0, 1):
        inter, union = np.count_nonzero(a[c] & b[c]), np.count_nonzero(a[c] | b[c])
        assert inter / union > 0.95


def test_geometry_only_keys_differ_and_defaults_keep_theirs(real):
    from kitti_lang.mapdb.build import db_key, plan_for_sequence

    plan = plan_for_sequence(real, "gt", FRAMES)
    assert "unlabelled_frames" in MapDBSettings().model_dump() and MapDBSettings().unlabelled_frames == "skip"
    assert db_key(plan, MapDBSettings()) != db_key(plan_for_sequence(real, "gt", FRAMES, MapDBSettings(
        unlabelled_frames="geometry")), MapDBSettings(unlabelled_frames="geometry"))


# ---- the command ------------------------------------------------------------------------------------------
def test_realism_command_writes_the_report(capsys, twin, tmp_path):
    from kitti_lang.cli import main

    out = tmp_path / "reports"
    with pytest.raises(SystemExit) as exc:
        main(["realism", "--root", str(DRIVE00), "--twin-root", str(twin.root), "--frames", "0:3", "--out", str(out)])
    cap = capsys.readouterr()
    assert exc.value.code == 0, cap.err
    assert "profile clean" in cap.out and "single scan road iou 0.367 (not met, target >= 0.6)" in cap.out
    md = (out / "realism.md").read_text()
    assert "**3 frames** (0-2)" in md and "**3 labelled frames** (0-2)" in md and "few frames" in md
    assert "profile **clean**" in md and "git commit:" in md and "- command: `kitti-lang " in md
    head = md[:md.index("Real scans:")]
    assert "**Data:** real KITTI 00 (test) scans" in head and "**Seen by calibration:**" in head
    assert "**Realism profile:** clean" in head and "**Commit:** `" in head
    assert "| single scan road iou >= 0.6 | 0.367 (not met) |" in md
    import csv

    rows = list(csv.DictReader(open(out / "realism.csv")))
    names = {r["measure"] for r in rows}
    assert {"points_per_scan", "range", "rings", "near_3m", "reflectance", "class_points", "single_scan_road_iou",
            "map_bev_class_l1", "occupancy_iou_free"} <= names and {r["profile"] for r in rows} == {"clean"}
    assert (out / "realism.png").read_bytes()[:4] == b"\x89PNG"


def test_realism_command_refuses_a_synthetic_root(capsys, twin, tmp_path):
    from kitti_lang.cli import main

    with pytest.raises(SystemExit) as exc:
        main(["realism", "--root", str(twin.root), "--out", str(tmp_path)])
    assert exc.value.code == 1 and "not real scans" in capsys.readouterr().err


def test_build_db_geometry_only_command(capsys, tmp_path):
    from kitti_lang.cli import main

    def run(*args):
        with pytest.raises(SystemExit) as exc:
            main(list(args))
        cap = capsys.readouterr()
        return exc.value.code, cap.out, cap.err

    base = ("--seq", "00", "--root", str(DRIVE00), "--cache-dir", str(tmp_path))
    code, out, err = run("build-db", *base, "--frames", "0:20", "--geometry-only")
    assert code == 0, err
    assert "20 registered (0..19)" in out and "geometry-only database" in out and "unlabelled" not in out.split("labels")[0]
    code, out, err = run("build-db", *base, "--frames", "0:20")
    assert code == 0 and "3 registered (0..2)" in out and "17 unlabelled" in out and "--geometry-only registers" in out
    npy = tmp_path / "occ.npy"
    code, out, err = run("bev", *base, "--frames", "0:20", "--frame", "15", "--occupancy", "--geometry-only",
                         "--npy", str(npy))
    assert code == 0, err
    assert np.load(npy).shape == (2, 128, 128) and "free" in out
    code, out, err = run("bev", *base, "--frame", "15", "--geometry-only")
    assert code == 1 and "add --occupancy" in err


@pytest.fixture(scope="module")
def kitti_like(real) -> dict:
    return realism_summary(real, KittiSequence(twin_for_frames("00", FRAMES, "kitti"), "00"), FRAMES)


def test_kitti_like_twin_is_closer_than_clean_where_issue_13_measures(clean, kitti_like):
    """The KITTI-like twin of 00 at drive00's labelled frames: the class-share target met, closer than clean on
    the class shares and the road of both BEVs (measured: single-scan road IoU 0.394, class L1 0.054; map BEV
    class L1 0.170); bounds with a margin."""
    t, d, c = kitti_like["targets"], kitti_like["distances"], clean["distances"]
    assert t["single_scan_class_l1"]["met"] and t["single_scan_class_l1"]["value"] < 0.08
    assert 0.36 < t["single_scan_road_iou"]["value"] < 0.6
    for name in ("single_scan_class_l1", "single_scan_road_iou", "map_bev_class_l1", "map_bev_road_iou", "class_points"):
        assert d[name] < c[name], (name, d[name], c[name])
    assert d["map_bev_class_l1"] < 0.22
    m = {x["measure"]: x for x in kitti_like["measures"]}
    assert "twin: 3 by point order" in m["rings"]["summary"] and d["rings"] < 0.08  # its lowest ring is short, not lost


def test_road_iou_diagnostics_bound_the_single_scan_road_iou(clean, kitti_like):
    """Where both sides observed a cell they agree on road; the real scans alone, one frame apart or with the
    sensor 2 cm higher / pitched 0.1 deg, share only ~0.5-0.6 of their road cells: the ring pattern, not the
    street layout, keeps the single-scan road IoU low."""
    for r in (clean, kitti_like):
        dg = r["diagnostics"]
        assert dg["road_iou_observed_both"] > 0.85 > r["targets"]["single_scan_road_iou"]["value"]
        refs = dg["references"]
        assert set(refs) == {"sensor 2 cm higher", "sensor pitched 0.1 deg", "next labelled real scan, same pose"}
        assert all(0.4 < v < 0.65 for v in refs.values()), refs
        rp = dg["road_plane"]  # the road plane under the sensor, real and twin, and the twin moved onto the real one
        assert -1.9 < rp["real"][0] < -1.6 and -1.9 < rp["twin"][0] < -1.6
        assert 0.2 < rp["road_iou_direct"] < 0.6 and 0.2 < rp["road_iou_twin_ground_on_real_plane"] < 0.6


def test_scenery_draws_spread_the_semantic_measures(real, kitti_like):
    """Twins of other world seeds at the labelled frames: seed 0's draw is the twin itself (a scan depends only on
    the world and the frame), other seeds give other values, and the page shows the spread and the targets."""
    from kitti_lang.eval.realism import DRAW_MEASURES, TARGETS, scenery_draws
    from kitti_lang.eval.realism_report import _scenery_draws

    dr = scenery_draws(real, "00", FRAMES, "kitti", [0, 1])
    assert dr["seeds"] == [0, 1] and set(dr["distances"]) == set(DRAW_MEASURES) and set(dr["targets"]) == set(TARGETS)
    for name in DRAW_MEASURES:
        assert dr["distances"][name][0] == pytest.approx(kitti_like["distances"][name], abs=1e-4), name
    assert dr["targets"]["single_scan_road_iou"][0] == pytest.approx(kitti_like["targets"]["single_scan_road_iou"]["value"], abs=1e-4)
    assert any(a != b for a, b in (dr["distances"][n] for n in DRAW_MEASURES))  # another street, other cells
    lines = _scenery_draws({"kitti": {**kitti_like, "draws": dr}}, ["kitti"])
    text = "\n".join(lines)
    assert "world seeds 0-1 (2 draws" in text and "| distance: single_scan_road_iou | " in text
    assert "kitti: single scan class l1 <= 0.15 in " in text and " of 2 draws" in text
