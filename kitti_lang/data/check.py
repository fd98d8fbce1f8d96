"""Validate a sequence and summarise it (``kitti-lang check``).

Every problem raises :class:`DataError` naming the file and the problem. A partial sequence (fewer scans
than frames in times.txt) is reported, not refused.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from kitti_lang.data.kitti import KittiSequence
from kitti_lang.data.labels import class_name
from kitti_lang.errors import DataError


@dataclass
class CheckSummary:
    seq: str
    root: str
    n_frames: int
    n_scans: int
    n_labels: int
    points_min: int
    points_median: int
    points_max: int
    calib_file: str
    calib_bundled: bool
    time_span_s: float
    poses: dict = field(default_factory=dict)  # source -> {"count", "file", "bundled", "length_m"}
    class_mix: dict = field(default_factory=dict)  # class name -> share, over the first labelled scan
    class_mix_frame: int | None = None
    warnings: list = field(default_factory=list)  # things that are usable but probably not what the user wants

    @property
    def partial(self) -> bool:
        return self.n_scans < self.n_frames

    def as_dict(self) -> dict:
        d = dict(self.__dict__)
        d["partial"] = self.partial
        return d


def check_sequence(seq: KittiSequence, progress=None) -> CheckSummary:
    """Validate every file of ``seq`` (every scan is read in full: NaN or infinite coordinates are refused)."""
    from kitti_lang.data.labels import SEMANTIC_KITTI_CLASSES

    from kitti_lang.data.kitti import INCOMPLETE, read_synth_json

    if (seq.root / "sequences" / seq.seq / INCOMPLETE).exists():
        raise DataError(seq.root / "sequences" / seq.seq / INCOMPLETE, "an unfinished kitti-lang build, not data")
    frames = seq.frames  # raises on no scans / stray names / frames beyond times.txt
    sizes = []
    for k, f in enumerate(frames):
        p = seq.scan_path(f)
        s = p.stat().st_size
        if s % 16:
            raise DataError(p, f"size {s} bytes is not a multiple of 16 (4 float32 per point); the file is truncated or not a KITTI scan")
        if s == 0:
            raise DataError(p, "empty scan")
        seq.scan(f)  # full read: refuses NaN / infinite coordinates
        sizes.append(s // 16)
        if progress:
            progress(k + 1, len(frames), "check scans")
    warnings = []
    synth = read_synth_json(seq.root / "sequences" / seq.seq)
    if synth:
        want = (synth.get("frames") or {}).get("with_scans")
        if want is not None and want != len(frames):
            raise DataError(seq.root / "sequences" / seq.seq / "synth.json",
                            f"records {want} scans, but {len(frames)} are present: the folder mixes builds or lost files")
    unknown: dict[int, int] = {}
    n_labels = 0
    first_labelled = None
    if seq.labels_dir.is_dir():
        for f, n in zip(frames, sizes):
            lp = seq.label_path(f)
            if not lp.is_file():
                continue
            s = lp.stat().st_size
            if s % 4:
                raise DataError(lp, f"size {s} bytes is not a multiple of 4 (one uint32 per point)")
            if s // 4 != n:
                raise DataError(lp, f"{s // 4} labels but the scan has {n} points")
            n_labels += 1
            if first_labelled is None:
                first_labelled = int(f)
            sem, _ = seq.labels(f)
            for cid in np.unique(sem).tolist():
                if cid not in SEMANTIC_KITTI_CLASSES:
                    unknown.setdefault(int(cid), int(f))
        stray = sorted(p for p in seq.labels_dir.glob("*.label") if not seq.scan_path(int(p.stem) if p.stem.isdigit() else -1).is_file())
        if stray:
            raise DataError(stray[0], "label file without a matching scan")
    if unknown:
        cid, f = min(unknown.items())
        more = f"; unknown ids in all: {', '.join(map(str, sorted(unknown)))}" if len(unknown) > 1 else ""
        warnings.append(f"{seq.label_path(f)}: class id {cid} is not a SemanticKITTI class; it maps to unlabelled{more}")
    calib = seq.calib  # raises on missing Tr
    assert calib["Tr"].shape == (4, 4)
    t = seq.times
    poses = {}
    for name, T, f in (("gt", seq.cam2world_gt, seq.gt_poses_file),
                       ("semantickitti", seq.cam2world_semantickitti, seq.semantickitti_poses_file)):
        if T is None:
            continue
        v2w = seq.velo2world(name)
        poses[name] = {"count": len(T), "file": str(f.path), "bundled": f.bundled,
                       "length_m": round(seq.trajectory_length(v2w), 1),
                       "length_present_m": round(seq.trajectory_length(v2w[frames]), 1)}
    mix, mix_frame = {}, None
    if first_labelled is not None:
        sem, _ = seq.labels(first_labelled)
        ids, counts = np.unique(sem, return_counts=True)
        order = np.argsort(-counts)
        mix = {class_name(ids[i]): round(float(counts[i]) / len(sem), 4) for i in order}
        mix_frame = first_labelled
    return CheckSummary(
        seq=seq.seq, root=str(seq.root), n_frames=seq.n_frames, n_scans=len(frames), n_labels=n_labels,
        points_min=int(min(sizes)), points_median=int(np.median(sizes)), points_max=int(max(sizes)),
        calib_file=str(seq.calib_file.path), calib_bundled=seq.calib_file.bundled,
        time_span_s=float(t[-1] - t[0]), poses=poses, class_mix=mix, class_mix_frame=mix_frame, warnings=warnings,
    )
