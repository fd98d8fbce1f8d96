"""Where a sequence's data comes from: real KITTI under the data root, or a built-in synthetic world.

``open_sequence("00")`` returns the real sequence when its scans are under the resolved root
(``--root`` > ``$KITTI_ROOT`` > ``sequences.yaml``); otherwise, for KITTI 00-21, the digital twin of that
sequence (built into the cache on first use; the twins of 11-21 follow SemanticKITTI's SuMa poses, not
ground truth, and their source note says so); for a town name in ``sequences.yaml``, that town.
Every command reports ``SourceInfo.describe()`` so a user always knows which data was used.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from kitti_lang.config import load_sequences, resolve_root
from kitti_lang.data.kitti import KittiSequence
from kitti_lang.errors import DataError


@dataclass(frozen=True)
class SourceInfo:
    kind: Literal["kitti", "twin", "town"]
    seq: str
    root: Path
    root_from: str  # "--root", "KITTI_ROOT", "sequences.yaml", "cache"
    note: str = ""

    def describe(self) -> str:
        what = {"kitti": "real KITTI", "twin": "built-in digital twin", "town": "procedural town"}[self.kind]
        s = f"sequence {self.seq}: {what} at {self.root} (root from {self.root_from})"
        return s + (f"; {self.note}" if self.note else "")

    def as_dict(self) -> dict:
        return {"kind": self.kind, "seq": self.seq, "root": str(self.root), "root_from": self.root_from, "note": self.note}


def has_real_scans(root: Path, seq: str) -> bool:
    d = root / "sequences" / seq / "velodyne"
    return d.is_dir() and any(d.glob("*.bin"))


def synthetic_kind(root: Path, seq: str) -> str | None:
    """"twin" or "town" when the sequence under ``root`` was written by kitti-lang's synthetic worlds
    (they leave ``synth.json`` beside the scans), else None."""
    meta = root / "sequences" / seq / "synth.json"
    if not meta.is_file():
        return None
    import json

    try:
        kind = json.loads(meta.read_text()).get("kind", "twin")
    except (OSError, ValueError):
        return "twin"
    return "town" if kind == "town" else "twin"


def open_sequence(seq: str, root: str | Path | None = None, *, synthetic_ok: bool = True,
                  progress=None) -> tuple[KittiSequence, SourceInfo]:
    """Open ``seq`` (``"00"``.. or a town name) from real data if present, else its synthetic world.

    ``root`` given explicitly must hold the sequence: an explicit root never silently falls back."""
    seqs = load_sequences()
    seq = f"{int(seq):02d}" if str(seq).isdigit() else str(seq)
    if root is not None and has_real_scans(Path(root).expanduser().resolve(), seq):
        r = Path(root).expanduser().resolve()
        kind = synthetic_kind(r, seq)
        return KittiSequence(r, seq), SourceInfo(kind or "kitti", seq, r, "--root",
                                                 "written by kitti-lang's synthetic worlds" if kind else "")
    from kitti_lang.config import town_entry

    if town_entry(seq, seqs) is not None:
        from kitti_lang.synth.build import ensure_town

        town_root = ensure_town(seq, progress=progress)
        return KittiSequence(town_root, seq), SourceInfo("town", seq, town_root, "cache")
    data_root, root_from = resolve_root(root, seqs)
    if has_real_scans(data_root, seq):
        kind = synthetic_kind(data_root, seq) or "kitti"
        return KittiSequence(data_root, seq), SourceInfo(kind, seq, data_root, root_from)
    if root_from == "--root" or not synthetic_ok:
        raise DataError(data_root / "sequences" / seq / "velodyne", "no scans for this sequence under the given root")
    if seq not in seqs.kitti:
        known = ", ".join(list(seqs.kitti) + list(seqs.towns))
        raise DataError(data_root / "sequences" / seq, f"no data and no built-in world for sequence {seq!r} (known: {known})")
    from kitti_lang.synth.build import ensure_twin

    from kitti_lang.synth.build import twin_pose_note

    twin_root = ensure_twin(seq, progress=progress)
    note = f"no real scans under {data_root}" + (f"; {twin_pose_note(seq)}" if twin_pose_note(seq) else "")
    return KittiSequence(twin_root, seq), SourceInfo("twin", seq, twin_root, "cache", note)
