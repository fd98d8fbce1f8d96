"""KITTI-layout writer for synthetic sequences (what pykitti, KISS-ICP and ``kitti-lang check`` read)::

    ROOT/sequences/<seq>/velodyne/NNNNNN.bin    float32 x, y, z, reflectance
    ROOT/sequences/<seq>/labels/NNNNNN.label    uint32 SemanticKITTI class | instance << 16
    ROOT/sequences/<seq>/calib.txt              P0..P3 and Tr (no blank lines: pykitti refuses them)
    ROOT/sequences/<seq>/times.txt              one timestamp a line, every frame
    ROOT/sequences/<seq>/roadgraph.json         ground-truth road graph (never read by the replay loop)
    ROOT/sequences/<seq>/synth.json             how it was made: generator version, settings, seed, stats
    ROOT/poses/<seq>.txt                        cam2world, 12 floats a line, every frame

Scans may be written for a subset of the frames (a partial sequence); times and poses always cover all.
"""

from __future__ import annotations

import json
import shutil
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np


class SequenceWriter:
    """Writes one sequence under ``root``; scans are written on a background thread (I/O overlaps raycasting)."""

    def __init__(self, root: str | Path, seq: str):
        self.root = Path(root)
        self.seq = seq
        self.seq_dir = self.root / "sequences" / seq
        (self.seq_dir / "velodyne").mkdir(parents=True, exist_ok=True)
        (self.seq_dir / "labels").mkdir(parents=True, exist_ok=True)
        (self.root / "poses").mkdir(parents=True, exist_ok=True)
        self._pool = ThreadPoolExecutor(max_workers=1)
        self._pending = []
        self.written: list[int] = []
        self.points: list[int] = []

    # ---- metadata --------------------------------------------------------------------------------------------
    def copy_calib(self, src: Path) -> Path:
        return Path(shutil.copyfile(src, self.seq_dir / "calib.txt"))

    def copy_times(self, src: Path) -> Path:
        return Path(shutil.copyfile(src, self.seq_dir / "times.txt"))

    def copy_poses(self, src: Path) -> Path:
        return Path(shutil.copyfile(src, self.root / "poses" / f"{self.seq}.txt"))

    def write_times(self, times: np.ndarray) -> Path:
        p = self.seq_dir / "times.txt"
        p.write_text("".join(f"{t:.6e}\n" for t in times))
        return p

    def write_poses(self, cam2world: np.ndarray) -> Path:
        p = self.root / "poses" / f"{self.seq}.txt"
        p.write_text(format_poses(cam2world))
        return p

    def write_json(self, name: str, obj) -> Path:
        p = self.seq_dir / name
        p.write_text(json.dumps(obj, indent=1, sort_keys=True, default=str) + "\n")
        return p

    # ---- scans -----------------------------------------------------------------------------------------------
    def add_scan(self, frame: int, points: np.ndarray, labels: np.ndarray) -> None:
        points = np.ascontiguousarray(points, dtype=np.float32)
        labels = np.ascontiguousarray(labels, dtype=np.uint32)
        if points.ndim != 2 or points.shape[1] != 4 or len(labels) != len(points):
            raise ValueError(f"scan {frame}: expected (N, 4) points and N labels, got {points.shape} and {labels.shape}")
        self.written.append(int(frame))
        self.points.append(len(points))
        self._pending.append(self._pool.submit(self._write, int(frame), points, labels))
        if len(self._pending) > 8:
            self._pending.pop(0).result()

    def _write(self, frame: int, points: np.ndarray, labels: np.ndarray) -> None:
        points.tofile(self.seq_dir / "velodyne" / f"{frame:06d}.bin")
        labels.tofile(self.seq_dir / "labels" / f"{frame:06d}.label")

    def close(self) -> None:
        for f in self._pending:
            f.result()
        self._pending.clear()
        self._pool.shutdown(wait=True)


def format_poses(T: np.ndarray) -> str:
    """KITTI pose lines (12 floats of the top 3x4 block, ``%.6e`` like the devkit)."""
    T = np.asarray(T, dtype=np.float64)
    return "".join(" ".join(f"{v:.6e}" for v in M[:3, :].ravel()) + "\n" for M in T)


def parse_poses(text: str) -> np.ndarray:
    rows = np.array([[float(v) for v in line.split()] for line in text.splitlines() if line.strip()])
    out = np.tile(np.eye(4), (len(rows), 1, 1))
    out[:, :3, :] = rows.reshape(-1, 3, 4)
    return out
