"""KITTI-layout writer for synthetic sequences (what pykitti, KISS-ICP and ``kitti-lang check`` read)::

    ROOT/sequences/<seq>/velodyne/NNNNNN.bin    float32 x, y, z, reflectance
    ROOT/sequences/<seq>/labels/NNNNNN.label    uint32 SemanticKITTI class | instance << 16
    ROOT/sequences/<seq>/calib.txt              P0..P3 and Tr (no blank lines: pykitti refuses them)
    ROOT/sequences/<seq>/times.txt              one timestamp a line, every frame
    ROOT/sequences/<seq>/roadgraph.json         ground-truth road graph (never read by the replay loop)
    ROOT/sequences/<seq>/synth.json             how it was made: generator version, settings, seed, stats
    ROOT/poses/<seq>.txt                        cam2world, 12 floats a line, every frame

Scans may be written for a subset of the frames (a partial sequence); times and poses always cover all.

Output safety (:func:`claim_output`): a root is written only if it is new, empty, or holds nothing but
sequences kitti-lang's synthetic worlds wrote (each with ``synth.json``); a sequence already there is
replaced only by one built with the same kind, seed and frames. A sequence is built in a temporary folder
``ROOT/.tmp-<seq>-p<pid>-*`` (its sequence folder carries the marker file ``incomplete`` until done) and
moved into place at the end (:meth:`SequenceWriter.commit`), so an interrupted build never looks like data.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from kitti_lang.errors import DataError

from kitti_lang.data.kitti import INCOMPLETE, read_synth_json  # noqa: F401 (re-exported: the writer's markers)

TMP_PREFIX = ".tmp-"


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def tmp_owner_pid(name: str) -> int | None:
    """The pid recorded in a ``.tmp-...-p<pid>-...`` folder name, or None."""
    for part in name.split("-"):
        if len(part) > 1 and part[0] == "p" and part[1:].isdigit():
            return int(part[1:])
    return None


def stale_tmp(path: Path) -> bool:
    """A ``.tmp-*`` build folder whose owning process is gone (pid in the name), so it is safe to remove."""
    pid = tmp_owner_pid(path.name)
    return pid is not None and pid != os.getpid() and not _pid_alive(pid)


def _own_tmp(entry: Path) -> bool:
    """A temporary build folder this writer makes: ``.tmp-<seq>-p<pid>-*`` holding only sequences/ and poses/."""
    if not (entry.name.startswith(TMP_PREFIX) and entry.is_dir() and not entry.is_symlink()
            and tmp_owner_pid(entry.name) is not None):
        return False
    try:
        return all(c.name in ("sequences", "poses", "replaced") for c in entry.iterdir())
    except OSError:
        return False


def claim_output(root: str | Path, seq: str) -> dict | None:
    """Check that ``root`` may receive sequence ``seq``; returns the ``synth.json`` of the sequence already
    there (None if there is none). Raises DataError, naming what is in the way, when ``root`` is a file or
    holds anything kitti-lang did not write (a real KITTI root, other files). Stale ``.tmp-*`` folders of
    interrupted builds are removed."""
    root = Path(root)
    if root.exists() and not root.is_dir():
        raise DataError(root, "output root exists and is not a folder")
    if not root.exists():
        return None
    foreign = []
    ours = set()
    for entry in sorted(root.iterdir()):
        if _own_tmp(entry):
            if stale_tmp(entry):
                shutil.rmtree(entry, ignore_errors=True)
            continue
        if entry.name == "sequences" and entry.is_dir():
            for d in sorted(entry.iterdir()):
                if d.is_dir() and read_synth_json(d) is not None:
                    ours.add(d.name)
                else:
                    foreign.append(d)
            continue
        if entry.name == "poses" and entry.is_dir():
            continue  # checked below, once the sequences are known
        foreign.append(entry)
    if (root / "poses").is_dir():
        foreign += [p for p in sorted((root / "poses").iterdir()) if not (p.suffix == ".txt" and p.stem in ours)]
    if foreign:
        what = foreign[0].relative_to(root)
        more = f" and {len(foreign) - 1} more" if len(foreign) > 1 else ""
        raise DataError(root, f"output root is not empty and holds data kitti-lang did not write ({what}{more}; "
                              "a real KITTI root?); nothing was written. Give a new or empty folder, or one holding "
                              "only kitti-lang twins and towns")
    return read_synth_json(root / "sequences" / seq) if seq in ours else None


def require_same_build(root: Path, existing: dict | None, want: dict) -> None:
    """Refuse to replace an existing sequence with a different build (it would mix two worlds' files)."""
    if existing is None:
        return
    have = {k: existing.get(k) for k in want}
    if have != want:
        diff = ", ".join(f"{k} {have[k]!r} there, {want[k]!r} asked" for k in want if have[k] != want[k])
        raise DataError(root / "sequences" / str(want.get("seq")) / "synth.json",
                        f"the output root already holds a different build of this sequence ({diff}); "
                        "nothing was written. Use another --out folder (or delete that sequence first)")


class SequenceWriter:
    """Writes one sequence under ``root``; scans are written on a background thread (I/O overlaps raycasting)."""

    def __init__(self, root: str | Path, seq: str):
        self.final_root = Path(root)
        self.final_root.mkdir(parents=True, exist_ok=True)
        self.root = Path(tempfile.mkdtemp(prefix=f"{TMP_PREFIX}{seq}-p{os.getpid()}-", dir=self.final_root))
        self.seq = seq
        self.seq_dir = self.root / "sequences" / seq
        self.seq_dir.mkdir(parents=True)
        (self.seq_dir / INCOMPLETE).write_text("kitti-lang is still writing this sequence (or was interrupted)\n")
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

    def commit(self) -> None:
        """Move the finished sequence from the temporary folder into the output root (replacing an earlier
        build of the same sequence, checked by :func:`require_same_build`)."""
        (self.seq_dir / INCOMPLETE).unlink()
        dst_seq = self.final_root / "sequences" / self.seq
        dst_seq.parent.mkdir(parents=True, exist_ok=True)
        (self.final_root / "poses").mkdir(parents=True, exist_ok=True)
        old = None
        if dst_seq.exists():
            old = self.root / "replaced"
            os.replace(dst_seq, old)
        os.replace(self.seq_dir, dst_seq)
        os.replace(self.root / "poses" / f"{self.seq}.txt", self.final_root / "poses" / f"{self.seq}.txt")
        shutil.rmtree(self.root, ignore_errors=True)
        self.root, self.seq_dir = self.final_root, dst_seq

    def abort(self) -> None:
        """Drop the temporary folder (after a failure or Ctrl-C); the output root is left as it was."""
        try:
            self.close()
        except BaseException:  # noqa: BLE001 - the original error matters, not this one
            pass
        if self.root != self.final_root:
            shutil.rmtree(self.root, ignore_errors=True)


def format_poses(T: np.ndarray) -> str:
    """KITTI pose lines (12 floats of the top 3x4 block, ``%.6e`` like the devkit)."""
    T = np.asarray(T, dtype=np.float64)
    return "".join(" ".join(f"{v:.6e}" for v in M[:3, :].ravel()) + "\n" for M in T)


def parse_poses(text: str) -> np.ndarray:
    rows = np.array([[float(v) for v in line.split()] for line in text.splitlines() if line.strip()])
    out = np.tile(np.eye(4), (len(rows), 1, 1))
    out[:, :3, :] = rows.reshape(-1, 3, 4)
    return out
