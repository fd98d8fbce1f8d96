"""Pose sources for a sequence, all as ``velo2world`` (N, 4, 4) over every frame of the sequence.

- ``gt``: KITTI ground truth ``poses/NN.txt`` (cam2world), moved to the velodyne frame with calib ``Tr``.
- ``semantickitti``: SemanticKITTI's SuMa poses ``sequences/NN/poses.txt``, same conversion.
- ``kiss-icp``: KISS-ICP odometry run over the scans present (cached in ``cache_dir()/poses``). Frames
  without a scan get NaN poses. The estimate starts at the ground-truth pose of the first present frame
  when ground truth exists (so maps from either source share a world frame), else at the identity.
  When ground truth exists, ``kiss_icp_poses`` also returns a :class:`DriftReport`.
"""

from __future__ import annotations

import json
import os
import tempfile
from typing import Literal
from collections.abc import Callable

import numpy as np

from kitti_lang.config import cache_dir, stable_hash
from kitti_lang.data.metrics import DriftReport, drift_report
from kitti_lang.errors import DataError, KittiLangError
from kitti_lang.frames import cam2world_to_velo2world

PoseSource = Literal["gt", "semantickitti", "kiss-icp"]
POSE_SOURCES: tuple[str, ...] = ("gt", "semantickitti", "kiss-icp")

Progress = Callable[[int, int, str], None]


def velo2world_from_source(seq, source: str, progress: Progress | None = None) -> np.ndarray:
    if source == "gt":
        if seq.cam2world_gt is None:
            raise DataError(seq.root / "poses" / f"{seq.seq}.txt", "no ground-truth poses for this sequence; use --poses kiss-icp")
        return cam2world_to_velo2world(seq.cam2world_gt, seq.velo2cam)
    if source == "semantickitti":
        if seq.cam2world_semantickitti is None:
            raise DataError(seq.seq_dir / "poses.txt", "no SemanticKITTI poses for this sequence; use --poses gt or kiss-icp")
        return cam2world_to_velo2world(seq.cam2world_semantickitti, seq.velo2cam)
    if source == "kiss-icp":
        return kiss_icp_poses(seq, progress=progress)[0]
    raise KittiLangError(f"unknown pose source {source!r}; choose one of {', '.join(POSE_SOURCES)}")


def _kiss_config(max_range: float, voxel_size: float):
    from kiss_icp.config import load_config

    cfg = load_config(None)
    cfg.data.max_range = max_range
    cfg.data.min_range = 1.0
    cfg.data.deskew = False
    cfg.mapping.voxel_size = voxel_size
    cfg.registration.max_num_threads = 0
    return cfg


def kiss_icp_poses(seq, frames: np.ndarray | None = None, max_range: float = 100.0, voxel_size: float = 1.0,
                   progress: Progress | None = None, use_cache: bool = True) -> tuple[np.ndarray, DriftReport | None]:
    """Run KISS-ICP over ``frames`` (default: all present scans, in order) and return velo2world for every
    frame of the sequence (NaN where not estimated) and the drift against ground truth if it exists."""
    frames = np.asarray(seq.frames if frames is None else frames, dtype=np.int64)
    if len(frames) < 2:
        raise DataError(seq.velodyne_dir, f"KISS-ICP needs at least 2 scans, found {len(frames)}")
    files = [seq.scan_path(f) for f in frames]
    key = stable_hash({
        "v": 1, "root": str(seq.root.resolve()), "seq": seq.seq, "frames": frames.tolist(),
        "sizes": [p.stat().st_size for p in files], "mtimes": [int(p.stat().st_mtime) for p in files],
        "changed": [[p.stat().st_ino, p.stat().st_ctime_ns] for p in files],  # a same-size rewrite with mtime restored
        "max_range": max_range, "voxel": voxel_size,
    })
    cdir = cache_dir() / "poses" / "kiss-icp"
    cfile = cdir / f"{seq.seq}-{key}.npz"
    if use_cache and cfile.is_file():
        est = np.load(cfile)["velo2world"]
    else:
        from kiss_icp.kiss_icp import KissICP

        odom = KissICP(config=_kiss_config(max_range, voxel_size))
        rel = np.empty((len(frames), 4, 4))
        for i, f in enumerate(frames):
            pts = seq.scan(f)[:, :3].astype(np.float64)
            odom.register_frame(pts, np.array([]))
            rel[i] = odom.last_pose
            if progress:
                progress(i + 1, len(frames), "KISS-ICP")
        est = np.full((seq.n_frames, 4, 4), np.nan)
        anchor = np.eye(4)
        if seq.cam2world_gt is not None:
            anchor = cam2world_to_velo2world(seq.cam2world_gt, seq.velo2cam)[frames[0]]
        est[frames] = anchor @ rel
        cdir.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=cdir, suffix=".npz")
        os.close(fd)
        np.savez(tmp, velo2world=est, frames=frames, meta=json.dumps({"max_range": max_range, "voxel_size": voxel_size}))
        os.replace(tmp, cfile)
    report = None
    if seq.cam2world_gt is not None:
        gt = cam2world_to_velo2world(seq.cam2world_gt, seq.velo2cam)
        report = drift_report(gt[frames], est[frames], step=max(1, 10 // max(1, int(np.median(np.diff(frames))))))
    return est, report
