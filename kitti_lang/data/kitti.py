"""Readers for KITTI odometry and SemanticKITTI files, with validation that names the file and problem.

Layout under a data root (KITTI odometry + SemanticKITTI)::

    ROOT/sequences/NN/velodyne/000000.bin   float32 x, y, z, reflectance
    ROOT/sequences/NN/labels/000000.label   uint32: low 16 bits class, high 16 bits instance
    ROOT/sequences/NN/calib.txt             P0..P3, Tr (velodyne -> camera 0)
    ROOT/sequences/NN/times.txt             one timestamp (s) per frame
    ROOT/sequences/NN/poses.txt             SemanticKITTI (SuMa) poses, camera frame (optional)
    ROOT/poses/NN.txt                       KITTI ground truth cam2world (optional; 00-10 only)

KITTI distributes calib/times/poses separately from the scans, so for sequences 00-10 a root with only
scans (and labels) falls back to the copies bundled with kitti-lang, and says so.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from kitti_lang.config import bundled_kitti_dir
from kitti_lang.data.labels import split_label
from kitti_lang.errors import DataError
from kitti_lang.frames import rigidity_error

CALIB_KEYS = ("P0", "P1", "P2", "P3", "Tr")


def read_scan(path: str | Path) -> np.ndarray:
    """A velodyne scan as (N, 4) float32 x, y, z, reflectance."""
    path = Path(path)
    if not path.is_file():
        raise DataError(path, "scan file not found")
    size = path.stat().st_size
    if size % 16:
        raise DataError(path, f"size {size} bytes is not a multiple of 16 (4 float32 per point); the file is truncated or not a KITTI scan")
    scan = np.fromfile(path, dtype=np.float32).reshape(-1, 4)
    if not np.isfinite(scan[:, :3]).all():
        raise DataError(path, "scan holds NaN or infinite coordinates")
    return scan


def read_labels(path: str | Path, n_points: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """SemanticKITTI labels as (semantic class uint16, instance uint16); checks the count against the scan."""
    path = Path(path)
    if not path.is_file():
        raise DataError(path, "label file not found")
    size = path.stat().st_size
    if size % 4:
        raise DataError(path, f"size {size} bytes is not a multiple of 4 (one uint32 per point)")
    raw = np.fromfile(path, dtype=np.uint32)
    if n_points is not None and len(raw) != n_points:
        raise DataError(path, f"{len(raw)} labels but the scan has {n_points} points")
    return split_label(raw)


def _read_matrix_lines(path: Path, what: str) -> np.ndarray:
    """Rows of 12 floats (3x4 matrices), blank lines ignored."""
    if not path.is_file():
        raise DataError(path, f"{what} file not found")
    rows = []
    for i, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip():
            continue
        vals = line.split()
        if len(vals) != 12:
            raise DataError(path, f"line {i}: expected 12 numbers (a 3x4 pose), got {len(vals)}")
        try:
            rows.append([float(v) for v in vals])
        except ValueError:
            raise DataError(path, f"line {i}: not a number in {line.strip()[:60]!r}") from None
    if not rows:
        raise DataError(path, f"{what} file is empty")
    M = np.asarray(rows).reshape(-1, 3, 4)
    out = np.tile(np.eye(4), (len(M), 1, 1))
    out[:, :3, :] = M
    return out


def read_poses(path: str | Path, what: str = "poses") -> np.ndarray:
    """A KITTI pose file (12 floats a line) as (N, 4, 4); refuses NaN and non-rigid rotations."""
    path = Path(path)
    T = _read_matrix_lines(path, what)
    bad = np.flatnonzero(~np.isfinite(T).all(axis=(1, 2)))
    if len(bad):
        raise DataError(path, f"line {bad[0] + 1}: pose holds NaN or infinite values")
    err = rigidity_error(T)
    bad = np.flatnonzero(err > 1e-3)
    if len(bad):
        raise DataError(path, f"line {bad[0] + 1}: rotation is not rigid (|R^T R - I| or |det R - 1| = {err[bad[0]]:.3g})")
    return T


def read_calib(path: str | Path) -> dict[str, np.ndarray]:
    """calib.txt as {P0..P3: (3, 4), Tr: (4, 4) velo2cam}. Blank lines (which break pykitti) are skipped."""
    path = Path(path)
    if not path.is_file():
        raise DataError(path, "calib file not found")
    out: dict[str, np.ndarray] = {}
    for i, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip():
            continue
        if ":" not in line:
            raise DataError(path, f"line {i}: expected 'KEY: 12 numbers', got {line.strip()[:60]!r}")
        key, vals = line.split(":", 1)
        try:
            v = np.array([float(x) for x in vals.split()])
        except ValueError:
            raise DataError(path, f"line {i}: not a number after {key.strip()}:") from None
        if len(v) != 12:
            raise DataError(path, f"line {i}: {key.strip()} has {len(v)} numbers, expected 12")
        out[key.strip()] = v.reshape(3, 4)
    missing = [k for k in CALIB_KEYS if k not in out]
    if "Tr" in missing:
        raise DataError(path, "no 'Tr' line (velodyne -> camera 0 transform); cannot place scans in the world")
    if missing:
        raise DataError(path, f"missing {', '.join(missing)}")
    Tr = np.eye(4)
    Tr[:3, :] = out["Tr"]
    if rigidity_error(Tr) > 1e-3:
        raise DataError(path, "Tr is not a rigid transform")
    out["Tr"] = Tr
    return out


def read_times(path: str | Path) -> np.ndarray:
    """times.txt as float64 seconds, checked to be increasing."""
    path = Path(path)
    if not path.is_file():
        raise DataError(path, "times file not found")
    try:
        t = np.array([float(x) for x in path.read_text().split()])
    except ValueError:
        raise DataError(path, "not a list of numbers (one timestamp per line)") from None
    if len(t) == 0:
        raise DataError(path, "times file is empty")
    if not np.isfinite(t).all():
        raise DataError(path, "timestamps hold NaN")
    if len(t) > 1 and (np.diff(t) <= 0).any():
        i = int(np.flatnonzero(np.diff(t) <= 0)[0])
        raise DataError(path, f"line {i + 2}: timestamps are not increasing")
    return t


@dataclass(frozen=True)
class SourcedFile:
    path: Path
    bundled: bool  # True when taken from kitti-lang's bundled copy because the root has none


class KittiSequence:
    """One KITTI odometry / SemanticKITTI sequence under a data root.

    ``frames`` are the frame indices present (scans on disk); a partial sequence (fewer scans than lines
    in times.txt) is usable: only the present frames are read. Poses are exposed in the velodyne frame
    (``velo2world``), the world being the velodyne frame of frame 0.
    """

    def __init__(self, root: str | Path, seq: str | int, allow_bundled: bool = True):
        self.root = Path(root).expanduser()
        self.seq = f"{int(seq):02d}" if str(seq).isdigit() else str(seq)
        self.seq_dir = self.root / "sequences" / self.seq
        self.allow_bundled = allow_bundled
        if not self.root.is_dir():
            raise DataError(self.root, "data root folder not found (set --root or KITTI_ROOT)")
        if not self.seq_dir.is_dir():
            raise DataError(self.seq_dir, "sequence folder not found")
        if not self.velodyne_dir.is_dir():
            raise DataError(self.velodyne_dir, "velodyne folder not found (no scans for this sequence)")

    # ---- files -------------------------------------------------------------------------------------------
    @property
    def velodyne_dir(self) -> Path:
        return self.seq_dir / "velodyne"

    @property
    def labels_dir(self) -> Path:
        return self.seq_dir / "labels"

    def _sourced(self, rel_in_root: str, what: str, required: bool = True) -> SourcedFile | None:
        p = self.root / rel_in_root
        if p.is_file():
            return SourcedFile(p, False)
        if self.allow_bundled:
            b = bundled_kitti_dir() / rel_in_root.replace("sequences/%s/poses.txt" % self.seq, "sequences/%s/semantickitti_poses.txt" % self.seq)
            if b.is_file():
                return SourcedFile(b, True)
        if required:
            raise DataError(p, f"{what} file not found")
        return None

    @cached_property
    def calib_file(self) -> SourcedFile:
        return self._sourced(f"sequences/{self.seq}/calib.txt", "calib")

    @cached_property
    def times_file(self) -> SourcedFile:
        return self._sourced(f"sequences/{self.seq}/times.txt", "times")

    @cached_property
    def gt_poses_file(self) -> SourcedFile | None:
        return self._sourced(f"poses/{self.seq}.txt", "ground-truth poses", required=False)

    @cached_property
    def semantickitti_poses_file(self) -> SourcedFile | None:
        return self._sourced(f"sequences/{self.seq}/poses.txt", "SemanticKITTI poses", required=False)

    # ---- contents ----------------------------------------------------------------------------------------
    @cached_property
    def calib(self) -> dict[str, np.ndarray]:
        return read_calib(self.calib_file.path)

    @property
    def velo2cam(self) -> np.ndarray:
        return self.calib["Tr"]

    @cached_property
    def times(self) -> np.ndarray:
        return read_times(self.times_file.path)

    @property
    def n_frames(self) -> int:
        """Frames in the sequence (lines of times.txt)."""
        return len(self.times)

    @cached_property
    def frames(self) -> np.ndarray:
        """Indices of the frames whose scan is present, sorted."""
        idx = []
        for p in self.velodyne_dir.glob("*.bin"):
            if not p.stem.isdigit():
                raise DataError(p, "scan name is not a frame number like 000042.bin")
            idx.append(int(p.stem))
        idx = np.array(sorted(idx), dtype=np.int64)
        if len(idx) == 0:
            raise DataError(self.velodyne_dir, "no .bin scans")
        if idx[-1] >= self.n_frames:
            raise DataError(self.velodyne_dir / f"{idx[-1]:06d}.bin",
                            f"frame {idx[-1]} is beyond the {self.n_frames} frames of {self.times_file.path}")
        return idx

    @property
    def is_partial(self) -> bool:
        return len(self.frames) < self.n_frames

    def scan_path(self, frame: int) -> Path:
        return self.velodyne_dir / f"{int(frame):06d}.bin"

    def label_path(self, frame: int) -> Path:
        return self.labels_dir / f"{int(frame):06d}.label"

    def has_labels(self, frame: int) -> bool:
        return self.label_path(frame).is_file()

    def scan(self, frame: int) -> np.ndarray:
        """(N, 4) float32 x, y, z, reflectance in the velodyne frame."""
        return read_scan(self.scan_path(frame))

    def labels(self, frame: int, n_points: int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(semantic uint16, instance uint16) for a frame, checked against the scan's point count."""
        if n_points is None:
            n_points = self.scan_path(frame).stat().st_size // 16
        return read_labels(self.label_path(frame), n_points)

    def _check_pose_count(self, T: np.ndarray, f: SourcedFile) -> np.ndarray:
        if len(T) != self.n_frames:
            raise DataError(f.path, f"{len(T)} poses but {self.n_frames} frames in {self.times_file.path}")
        return T

    @cached_property
    def cam2world_gt(self) -> np.ndarray | None:
        """KITTI ground truth (N, 4, 4) camera-0 poses, or None where the sequence has none."""
        f = self.gt_poses_file
        return None if f is None else self._check_pose_count(read_poses(f.path, "ground-truth poses"), f)

    @cached_property
    def cam2world_semantickitti(self) -> np.ndarray | None:
        f = self.semantickitti_poses_file
        return None if f is None else self._check_pose_count(read_poses(f.path, "SemanticKITTI poses"), f)

    def velo2world(self, source: str = "gt") -> np.ndarray:
        """(N, 4, 4) velodyne poses for every frame of the sequence from a pose source.

        ``gt``: KITTI ground truth; ``semantickitti``: SemanticKITTI's SuMa poses; ``kiss-icp``: KISS-ICP run
        over the present scans (cached), see :mod:`kitti_lang.data.poses`."""
        from kitti_lang.data.poses import velo2world_from_source

        return velo2world_from_source(self, source)

    def to_pykitti(self):
        """The same sequence as a ``pykitti.odometry`` object (for interop; needs calib/times under the root)."""
        import pykitti

        return pykitti.odometry(str(self.root), self.seq)

    def trajectory_length(self, velo2world: np.ndarray) -> float:
        d = np.diff(velo2world[:, :3, 3], axis=0)
        return float(np.linalg.norm(d, axis=1).sum())

    def __repr__(self) -> str:
        return f"KittiSequence(root={str(self.root)!r}, seq={self.seq!r})"


# A KITTI-layout sequence written by kitti-lang's synthetic worlds carries synth.json beside its scans; while
# it is being written (or when the build was interrupted) also this marker file. Readers never take such a
# sequence for data.
INCOMPLETE = "incomplete"


def read_synth_json(seq_dir: Path) -> dict | None:
    """The ``synth.json`` of a sequence folder written by kitti-lang (None: none there; {}: unreadable)."""
    import json

    p = seq_dir / "synth.json"
    if not p.is_file():
        return None
    try:
        return json.loads(p.read_text())
    except (OSError, ValueError, UnicodeDecodeError):
        return {}
