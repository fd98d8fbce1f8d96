"""The data layer on real KITTI / SemanticKITTI files (../shared/kitti)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial import cKDTree

from kitti_lang.data.kitti import KittiSequence, read_calib
from kitti_lang.data.labels import CLASS_ID, MOVING_CLASSES, SEMANTIC_KITTI_CLASSES, default_taxonomy
from kitti_lang.data.metrics import drift_report, segment_errors
from kitti_lang.frames import invert, transform_points

from .conftest import SHARED_KITTI


@pytest.fixture(scope="module")
def seq(real_root):
    return KittiSequence(real_root, "00")


def _static_world_points(seq, frame, velo2world):
    scan = seq.scan(frame)
    sem, _ = seq.labels(frame, len(scan))
    r = np.linalg.norm(scan[:, :3], axis=1)
    keep = (r > 3) & (r < 40) & ~np.isin(sem, list(MOVING_CLASSES) + [0, 1])
    return transform_points(velo2world[frame], scan[keep, :3])


def _median_nn(seq, velo2world, frame):
    ref = cKDTree(_static_world_points(seq, 0, velo2world))
    d, _ = ref.query(_static_world_points(seq, frame, velo2world))
    return float(np.median(d))


def test_partial_sequence_is_usable(seq):
    assert seq.n_frames == 4541
    assert list(seq.frames) == [0, 1, 2, 3, 4, 5]
    assert seq.is_partial
    assert [seq.has_labels(f) for f in range(6)] == [True, True, True, False, False, False]


def test_scans_register_with_velo2world_and_worse_without_tr(seq):
    v2w = seq.velo2world("gt")
    no_tr = seq.cam2world_gt  # camera poses used as if they were velodyne poses
    for frame in (1, 2):
        good = _median_nn(seq, v2w, frame)
        bad = _median_nn(seq, no_tr, frame)
        assert good < 0.12, f"frame {frame}: median NN {good:.3f} m with velo2world"
        assert bad > 2 * good, f"frame {frame}: without Tr {bad:.3f} m vs {good:.3f} m with"


def test_labels_counts_and_class_mix(seq):
    scan = seq.scan(0)
    assert scan.dtype == np.float32 and scan.shape[1] == 4 and len(scan) > 100_000
    sem, inst = seq.labels(0)
    assert len(sem) == len(scan)
    assert set(np.unique(sem)) <= set(SEMANTIC_KITTI_CLASSES)
    ids, counts = np.unique(sem, return_counts=True)
    top4 = set(ids[np.argsort(-counts)[:4]])
    assert CLASS_ID["road"] in top4 and CLASS_ID["building"] in top4
    assert inst[sem == CLASS_ID["car"]].max() > 0  # cars carry instance ids
    ch = default_taxonomy().class_to_channel_lut[sem]
    assert (np.bincount(ch, minlength=9)[[1, 2, 4]] > 1000).all()  # building, road, vegetation


def test_matches_pykitti(full_root):
    seq = KittiSequence(full_root, "00", allow_bundled=False)
    pk = seq.to_pykitti()
    assert np.allclose(pk.calib.T_cam0_velo, seq.velo2cam)
    assert len(pk.poses) == seq.n_frames
    v2w_pk = np.array([np.linalg.inv(pk.calib.T_cam0_velo) @ P @ pk.calib.T_cam0_velo for P in pk.poses])
    assert np.allclose(v2w_pk, seq.velo2world("gt"), atol=1e-9)
    assert np.array_equal(pk.get_velo(3), seq.scan(3))
    assert abs(pk.timestamps[1].total_seconds() - seq.times[1]) < 1e-6


def test_semantickitti_poses_differ_from_gt_but_are_rigid(seq):
    gt, sk = seq.velo2world("gt"), seq.velo2world("semantickitti")
    assert gt.shape == sk.shape == (4541, 4, 4)
    assert 1.0 < np.linalg.norm(gt[:, :3, 3] - sk[:, :3, 3], axis=1).max() < 50  # README: up to 13 m on 00


def test_calib_with_trailing_blank_line(tmp_path):
    text = (SHARED_KITTI / "sequences" / "00" / "calib.txt").read_text()
    p = tmp_path / "calib.txt"
    p.write_text(text + "\n\n")
    assert np.allclose(read_calib(p)["Tr"], read_calib(SHARED_KITTI / "sequences" / "00" / "calib.txt")["Tr"])


def test_segment_metric_on_known_drift(seq):
    gt = seq.velo2world("gt")[:1500]
    t, r, n = segment_errors(gt, gt)
    assert n > 100 and t == pytest.approx(0, abs=1e-9) and r == pytest.approx(0, abs=1e-6)
    scaled = gt.copy()
    scaled[:, :3, 3] *= 1.02  # 2 % of each segment's chord: <= 2 % of its path length, = 2 % if straight
    rep = drift_report(gt, scaled)
    assert 0.8 < rep.translation_pct <= 2.0
    assert rep.rotation_deg_per_100m == pytest.approx(0, abs=1e-6)
    assert rep.ate_rmse_m > 1.0


def test_kiss_icp_on_real_scans(seq):
    """KISS-ICP on the six real scans. It agrees with SemanticKITTI's (SuMa) poses within a few cm per
    frame. The KITTI ground truth moves 0.86 m/frame here while both scan-based estimates see 0.67-0.74 m;
    open3d point-to-plane ICP started at the ground truth also converges to 0.69 m: the ground truth and
    the scans disagree by 12-18 cm/frame at the start of 00, so it is checked with that tolerance."""
    from kitti_lang.data.poses import kiss_icp_poses

    est, report = kiss_icp_poses(seq)
    assert report is not None and report.n_segments == 0  # < 100 m: no devkit segment
    rel = lambda P: np.array([(invert(P[i]) @ P[i + 1])[:3, 3] for i in range(5)])
    d_sk = np.linalg.norm(rel(est[:6]) - rel(seq.velo2world("semantickitti")[:6]), axis=1)
    d_gt = np.linalg.norm(rel(est[:6]) - rel(seq.velo2world("gt")[:6]), axis=1)
    assert d_sk.max() < 0.05, d_sk
    assert d_gt.max() < 0.20, d_gt
    assert np.isnan(est[6:]).all()  # frames without a scan
