"""Rigid transforms, named ``A2B``: a matrix ``velo2cam`` maps points from the velodyne frame to the
camera frame (``p_cam = velo2cam @ p_velo``). Poses are 4x4 homogeneous matrices (SE(3)) or
(x, y, yaw) triples in a plane (SE(2)).

Conventions used across kitti-lang:
- KITTI ground truth ``poses/NN.txt`` holds ``cam2world`` (T_w_cam0): camera-0 of frame i to camera-0 of frame 0.
- ``calib.txt`` ``Tr`` is ``velo2cam`` (velodyne to camera 0).
- ``velo2world = inv(velo2cam) @ cam2world @ velo2cam``: the world frame is the velodyne frame of the
  first frame, so it is z-up, x forward at the start. Virtual poses (x, y, yaw) live in its xy plane.
- Ego frame: x forward, y left, z up (the velodyne frame, projected to the plane).
"""

from __future__ import annotations

import numpy as np

from kitti_lang.errors import KittiLangError


def check_transform(T: np.ndarray, name: str = "transform") -> np.ndarray:
    """Return ``T`` as float64 (4, 4) or raise, naming the bad shape."""
    T = np.asarray(T, dtype=np.float64)
    if T.shape != (4, 4):
        raise KittiLangError(f"Expected {name} with shape (4, 4), got array of shape {T.shape}")
    return T


def check_transforms(T: np.ndarray, name: str = "transforms") -> np.ndarray:
    """Return a stack of transforms as float64 (N, 4, 4) or raise, naming the bad shape."""
    T = np.asarray(T, dtype=np.float64)
    if T.ndim != 3 or T.shape[1:] != (4, 4):
        raise KittiLangError(f"Expected {name} with shape (N, 4, 4), got array of shape {T.shape}")
    return T


def rigidity_error(T: np.ndarray) -> np.ndarray:
    """Max |R^T R - I| and |det R - 1| per transform, for (..., 4, 4) stacks."""
    R = np.asarray(T)[..., :3, :3]
    orth = np.abs(np.einsum("...ji,...jk->...ik", R, R) - np.eye(3)).max(axis=(-1, -2))
    det = np.abs(np.linalg.det(R) - 1.0)
    return np.maximum(orth, det)


def invert(T: np.ndarray) -> np.ndarray:
    """Inverse of rigid transforms (..., 4, 4), exact for rigid input."""
    T = np.asarray(T, dtype=np.float64)
    out = np.zeros_like(T)
    R = T[..., :3, :3]
    Rt = np.swapaxes(R, -1, -2)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", Rt, T[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def cam2world_to_velo2world(cam2world: np.ndarray, velo2cam: np.ndarray) -> np.ndarray:
    """KITTI camera poses to velodyne poses: ``velo2world = inv(velo2cam) @ cam2world @ velo2cam``."""
    cam2world = check_transforms(cam2world, "cam2world poses")
    velo2cam = check_transform(velo2cam, "velo2cam (calib Tr)")
    return np.linalg.inv(velo2cam) @ cam2world @ velo2cam  # true inverse: KITTI Tr is only rigid to ~1e-7


def transform_points(A2B: np.ndarray, points_A: np.ndarray) -> np.ndarray:
    """Apply a (4, 4) transform to (N, 3) points."""
    P = np.asarray(points_A)
    return P[:, :3] @ A2B[:3, :3].T + A2B[:3, 3]


def yaw_of(T: np.ndarray) -> np.ndarray:
    """Heading (rad) of the x axis of transforms (..., 4, 4) in the xy plane."""
    T = np.asarray(T)
    return np.arctan2(T[..., 1, 0], T[..., 0, 0])


def se2(x: float, y: float, yaw: float) -> np.ndarray:
    """A 3x3 homogeneous SE(2) matrix ``ego2world`` for a planar pose."""
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, x], [s, c, y], [0.0, 0.0, 1.0]])


def se2_to_se3(x: float, y: float, yaw: float, z: float = 0.0) -> np.ndarray:
    """A planar pose as a 4x4 ``ego2world`` (rotation about z only)."""
    c, s = np.cos(yaw), np.sin(yaw)
    T = np.eye(4)
    T[:2, :2] = [[c, -s], [s, c]]
    T[:3, 3] = [x, y, z]
    return T


def se3_to_se2(T: np.ndarray) -> tuple[float, float, float]:
    """Project a 4x4 pose onto the plane: (x, y, yaw)."""
    T = check_transform(T, "pose")
    return float(T[0, 3]), float(T[1, 3]), float(yaw_of(T))


def world2ego_points_2d(points_world_xy: np.ndarray, x: float, y: float, yaw: float) -> np.ndarray:
    """Express world-plane points (N, 2) in the ego frame of pose (x, y, yaw)."""
    c, s = np.cos(yaw), np.sin(yaw)
    d = np.asarray(points_world_xy) - (x, y)
    return np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=1)


def ego2world_points_2d(points_ego_xy: np.ndarray, x: float, y: float, yaw: float) -> np.ndarray:
    """Express ego-frame points (N, 2) in the world plane."""
    c, s = np.cos(yaw), np.sin(yaw)
    p = np.asarray(points_ego_xy)
    return np.stack([c * p[:, 0] - s * p[:, 1] + x, s * p[:, 0] + c * p[:, 1] + y], axis=1)


def wrap_angle(a):
    """Wrap angles to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi
