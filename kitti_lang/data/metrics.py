"""Odometry accuracy metrics: the KITTI devkit segment metric and absolute trajectory error.

``segment_errors`` follows the KITTI odometry devkit (``evaluate_odometry.cpp``): for every 10th frame as
a start and each segment length 100, 200, ..., 800 m along the ground-truth path, compare the relative
motion of estimate and ground truth; report translation error in % and rotation error in deg/100 m.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kitti_lang.frames import check_transforms, invert

SEGMENT_LENGTHS = (100, 200, 300, 400, 500, 600, 700, 800)


@dataclass(frozen=True)
class DriftReport:
    translation_pct: float  # mean over segments, % of segment length (NaN when the path is < 100 m)
    rotation_deg_per_100m: float
    n_segments: int
    ate_rmse_m: float  # after a rigid (Umeyama, no scale) alignment
    path_length_m: float

    def as_dict(self) -> dict:
        return dict(self.__dict__)

    def describe(self) -> str:
        if self.n_segments:
            seg = f"{self.translation_pct:.2f} % translation, {self.rotation_deg_per_100m:.3f} deg/100 m over {self.n_segments} segments"
        else:
            seg = "path shorter than 100 m: no KITTI segment error"
        return f"{seg}; ATE {self.ate_rmse_m:.3f} m over {self.path_length_m:.0f} m"


def _rotation_angle(R: np.ndarray) -> np.ndarray:
    """Rotation angle (rad); atan2 of the skew and trace parts, which stays exact near 0 where the devkit's
    arccos((trace - 1) / 2) loses precision for not-quite-orthonormal matrices."""
    c = (np.trace(R, axis1=-2, axis2=-1) - 1.0) / 2.0
    w = np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]], -1)
    return np.arctan2(np.linalg.norm(w, axis=-1) / 2.0, c)


def path_distances(poses: np.ndarray) -> np.ndarray:
    d = np.linalg.norm(np.diff(poses[:, :3, 3], axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(d)])


def segment_errors(gt: np.ndarray, est: np.ndarray, lengths=SEGMENT_LENGTHS, step: int = 10):
    """(translation %, rotation deg/100 m, number of segments) by the KITTI devkit's rule."""
    gt, est = check_transforms(gt, "ground-truth poses"), check_transforms(est, "estimated poses")
    if len(gt) != len(est):
        raise ValueError(f"ground truth has {len(gt)} poses, estimate {len(est)}")
    dist = path_distances(gt)
    t_errs, r_errs = [], []
    for first in range(0, len(gt), step):
        for L in lengths:
            last = int(np.searchsorted(dist, dist[first] + L, side="right"))
            if last >= len(gt):
                continue
            d_gt = invert(gt[first]) @ gt[last]
            d_est = invert(est[first]) @ est[last]
            err = invert(d_est) @ d_gt
            t_errs.append(np.linalg.norm(err[:3, 3]) / L)
            r_errs.append(_rotation_angle(err[:3, :3]) / L)
    if not t_errs:
        return float("nan"), float("nan"), 0
    return float(np.mean(t_errs) * 100), float(np.degrees(np.mean(r_errs)) * 100), len(t_errs)


def umeyama_rigid(src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Rigid 4x4 transform minimising |T src - dst| (Umeyama 1991, no scale); src/dst (N, 3)."""
    mu_s, mu_d = src.mean(0), dst.mean(0)
    C = (dst - mu_d).T @ (src - mu_s) / len(src)
    U, _, Vt = np.linalg.svd(C)
    S = np.eye(3)
    if np.linalg.det(U) * np.linalg.det(Vt) < 0:
        S[2, 2] = -1
    R = U @ S @ Vt
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = mu_d - R @ mu_s
    return T


def ate_rmse(gt: np.ndarray, est: np.ndarray) -> float:
    """Absolute trajectory error (RMSE of positions, metres) after rigid alignment."""
    p_gt, p_est = gt[:, :3, 3], est[:, :3, 3]
    T = umeyama_rigid(p_est, p_gt)
    aligned = p_est @ T[:3, :3].T + T[:3, 3]
    return float(np.sqrt(np.mean(np.sum((aligned - p_gt) ** 2, axis=1))))


def drift_report(gt: np.ndarray, est: np.ndarray, step: int = 10) -> DriftReport:
    t, r, n = segment_errors(gt, est, step=step)
    return DriftReport(t, r, n, ate_rmse(gt, est), float(path_distances(gt)[-1]))
