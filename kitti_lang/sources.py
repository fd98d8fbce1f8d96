"""Where a sequence's data comes from: real KITTI under the data root, or a built-in synthetic world.

``open_sequence("00")`` returns the real sequence when its scans are under the resolved root
(``--root`` > ``$KITTI_ROOT`` > ``sequences.yaml``); otherwise, for KITTI 00-21, the digital twin of that
sequence (built into the cache on first use; the twins of 11-21 follow SemanticKITTI's SuMa poses, not
ground truth, and their source note says so); for a town name in ``sequences.yaml``, that town.
Built-in worlds are built under a realism profile (``profile=`` > ``$KITTI_LANG_PROFILE`` >
``sequences.yaml`` ``synthetic_profile``; see :mod:`kitti_lang.synth.profiles`), so every command that opens
sequences (replay, sweep, benchmark, wgn, build-db, bev, ...) follows ``KITTI_LANG_PROFILE=kitti``.
Every command reports ``SourceInfo.describe()`` so a user always knows which data was used, and the
profile of a synthetic world is part of it.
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
    profile: str | None = None  # realism profile of a synthetic world ("clean", "kitti", ...); None for real data

    def describe(self) -> str:
        what = {"kitti": "real KITTI", "twin": "built-in digital twin", "town": "procedural town"}[self.kind]
        if self.profile is not None:
            what += f" (realism profile {self.profile})"
        s = f"sequence {self.seq}: {what} at {self.root} (root from {self.root_from})"
        return s + (f"; {self.note}" if self.note else "")

    def as_dict(self) -> dict:
        d = {"kind": self.kind, "seq": self.seq, "root": str(self.root), "root_from": self.root_from, "note": self.note}
        if self.profile is not None:
            d["profile"] = self.profile
        return d


def has_real_scans(root: Path, seq: str) -> bool:
    d = root / "sequences" / seq / "velodyne"
    return d.is_dir() and any(d.glob("*.bin"))


def synthetic_kind(root: Path, seq: str) -> str | None:
    """"twin" or "town" when the sequence under ``root`` was written by kitti-lang's synthetic worlds
    (they leave ``synth.json`` beside the scans), else None."""
    return synthetic_meta(root, seq)[0]


def synthetic_meta(root: Path, seq: str) -> tuple[str | None, str | None]:
    """(kind, realism profile) of a sequence written by kitti-lang's synthetic worlds, else (None, None).
    Worlds written before profiles existed record none: they are ``clean``."""
    meta = root / "sequences" / seq / "synth.json"
    if not meta.is_file():
        return None, None
    import json

    try:
        info = json.loads(meta.read_text())
    except (OSError, ValueError):
        return "twin", "clean"
    kind = "town" if info.get("kind", "twin") == "town" else "twin"
    prof = info.get("profile") or {}
    return kind, (prof.get("name", "clean") if isinstance(prof, dict) else str(prof))


def refuse_incomplete(root: Path, seq: str) -> None:
    """An interrupted kitti-lang build (marker file ``incomplete``) is never read as data."""
    from kitti_lang.synth.writer import INCOMPLETE

    marker = root / "sequences" / seq / INCOMPLETE
    if marker.exists():
        raise DataError(marker, "this sequence is an unfinished kitti-lang build (interrupted or still running); "
                                "it is not data. Rebuild it with `kitti-lang twin`/`kitti-lang town`, or delete it")


def check_frame_count(sequence: KittiSequence, seqs) -> None:
    """sequences.yaml's frame count of a KITTI sequence must match its times.txt (a wrong count would make
    every frame bound in the project wrong)."""
    entry = seqs.kitti.get(sequence.seq)
    if entry is None:
        return
    n = sequence.n_frames
    if entry.frames != n:
        from kitti_lang.config import sequences_path

        raise DataError(sequences_path(), f"kitti.{sequence.seq}.frames is {entry.frames}, but "
                                          f"{sequence.times_file.path} has {n} frames; fix one of them")


def open_sequence(seq: str, root: str | Path | None = None, *, synthetic_ok: bool = True,
                  progress=None, profile: str | None = None) -> tuple[KittiSequence, SourceInfo]:
    """Open ``seq`` (``"00"``.. or a town name) from real data if present, else its synthetic world, built
    under realism ``profile`` (None: ``$KITTI_LANG_PROFILE``, else sequences.yaml ``twin_profile`` for a twin,
    ``synthetic_profile`` for a town).

    ``root`` given explicitly must hold the sequence: an explicit root never silently falls back."""
    seqs = load_sequences()
    seq = f"{int(seq):02d}" if str(seq).isdigit() else str(seq)
    if root is not None:
        refuse_incomplete(Path(root).expanduser().resolve(), seq)
    if root is not None and has_real_scans(Path(root).expanduser().resolve(), seq):
        r = Path(root).expanduser().resolve()
        kind, prof = synthetic_meta(r, seq)
        sequence = KittiSequence(r, seq)
        check_frame_count(sequence, seqs)
        return sequence, SourceInfo(kind or "kitti", seq, r, "--root",
                                    "written by kitti-lang's synthetic worlds" if kind else "", prof)
    from kitti_lang.config import town_entry

    if town_entry(seq, seqs) is not None:
        from kitti_lang.synth.build import ensure_town
        from kitti_lang.synth.profiles import resolve_profile_name

        name = resolve_profile_name(profile, seqs)
        town_root = ensure_town(seq, progress=progress, profile=name)
        return KittiSequence(town_root, seq), SourceInfo("town", seq, town_root, "cache", profile=name)
    data_root, root_from = resolve_root(root, seqs)
    refuse_incomplete(data_root, seq)
    if has_real_scans(data_root, seq):
        kind, prof = synthetic_meta(data_root, seq)
        sequence = KittiSequence(data_root, seq)
        check_frame_count(sequence, seqs)
        return sequence, SourceInfo(kind or "kitti", seq, data_root, root_from, profile=prof)
    if root_from == "--root" or not synthetic_ok:
        raise DataError(data_root / "sequences" / seq / "velodyne", "no scans for this sequence under the given root")
    if seq not in seqs.kitti:
        known = ", ".join(list(seqs.kitti) + list(seqs.towns))
        raise DataError(data_root / "sequences" / seq, f"no data and no built-in world for sequence {seq!r} (known: {known})")
    from kitti_lang.synth.build import ensure_twin
    from kitti_lang.synth.profiles import resolve_profile_name

    from kitti_lang.synth.build import twin_pose_note

    name = resolve_profile_name(profile, seqs, kind="twin")
    twin_root = ensure_twin(seq, progress=progress, profile=name)
    note = f"no real scans under {data_root}" + (f"; {twin_pose_note(seq)}" if twin_pose_note(seq) else "")
    sequence = KittiSequence(twin_root, seq)
    check_frame_count(sequence, seqs)
    return sequence, SourceInfo("twin", seq, twin_root, "cache", note, name)
