"""What is in the cache folder (``kitti-lang cache``), and which of it kitti-lang may remove.

Only entries kitti-lang recognises as its own are ever removed: in the kind folders ``twins/``, ``towns/``
(``<name>-<hash16>/`` with ``sequences/*/synth.json``), ``mapdb/``, ``datasets/`` (``<name>-<hash16>/`` with
``meta.json``), ``poses/kiss-icp/<seq>-<hash16>.npz`` and ``numba/`` (numba's compiled code of the NLE decoder,
:mod:`kitti_lang.language.compiled`: ``<folder>_<sha1>/`` with ``*.nbi`` indexes, one per place the package was
run from; recompiled on the next use), plus the temporary folders of builds in progress or interrupted
(removed once their process is gone, or after a day when the name records no process). Anything else under
the cache folder is listed as foreign and left alone.

An entry is *stale* when the current code can never read it again: a twin or town written by another generator
version than :data:`kitti_lang.synth.build.GENERATOR_VERSION` (its key holds the version, so a new version
builds a new entry beside it), and a map database or waypoint dataset built from a cache world that is stale
or gone (their ``meta.json`` records the folder they were built from). ``kitti-lang cache --clean --stale``
removes only those.
"""

from __future__ import annotations

import json
import math
import re
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

from kitti_lang.errors import ConfigError

_HASHED = re.compile(r"^[\w.+@-]+-[0-9a-f]{16}$")  # <world>[@<profile>]-<hash16>
_NUMBA = re.compile(r"^\w+_[0-9a-f]{40}$")  # numba's cache subfolder: the module's folder name and its path's sha1
_NPZ = re.compile(r"^[\w.+-]+-[0-9a-f]{16}\.npz$")
_TMP_NPZ = re.compile(r"^tmp[\w]{8}\.npz$")  # tempfile.mkstemp(suffix=".npz") of the KISS-ICP pose cache
_TMP_DIR = re.compile(r"^(\.tmp-.+|\..+-[0-9a-f]{16}-[\w]{8})$")  # build folders (synth/mapdb; datasets)
TMP_GRACE_DAYS = 1.0
KINDS = ("twins", "towns", "mapdb", "datasets", "poses", "numba")


@dataclass
class CacheEntry:
    path: Path
    kind: str  # the kind folder, or "" for something outside them
    state: str  # "entry" (a cache entry), "tmp" (a build folder), "foreign" (not kitti-lang's)
    size: int
    age_days: float
    removable: bool = False  # with --clean at the given --older-than (and --stale)
    why: str = ""
    stale: str = ""  # why the current code can never read this entry again ("" when it can)

    def rel(self, root: Path) -> str:
        return self.path.relative_to(root).as_posix()


def check_older_than(days: float) -> float:
    if not math.isfinite(days) or days < 0:
        raise ConfigError(f"--older-than {days}: expected a number of days >= 0 (0: every entry)")
    return days


def _size(p: Path) -> int:
    try:
        if p.is_symlink() or not p.is_dir():
            return p.lstat().st_size
        return sum(f.lstat().st_size for f in p.rglob("*") if not f.is_dir() or f.is_symlink())
    except OSError:
        return 0


def _age_days(p: Path, now: float) -> float:
    try:
        return max(0.0, (now - p.lstat().st_mtime) / 86400)
    except OSError:
        return 0.0


def _tmp_pid(name: str) -> int | None:
    from kitti_lang.synth.writer import tmp_owner_pid

    pid = tmp_owner_pid(name)
    if pid is None:  # mapdb: .tmp-<name>-<pid>-<random>
        parts = name.split("-")
        if len(parts) >= 3 and parts[-2].isdigit():
            pid = int(parts[-2])
    return pid


def _is_own_entry(kind: str, p: Path) -> bool:
    if p.is_symlink():
        return False
    if kind in ("twins", "towns"):
        return p.is_dir() and bool(_HASHED.match(p.name)) and any(p.glob("sequences/*/synth.json"))
    if kind in ("mapdb", "datasets"):
        return p.is_dir() and bool(_HASHED.match(p.name)) and (p / "meta.json").is_file()
    if kind == "numba":
        return p.is_dir() and bool(_NUMBA.match(p.name)) and any(p.glob("*.nbi"))
    return False


def _read_json(path: Path) -> dict:
    try:
        d = json.loads(path.read_text())
    except (OSError, ValueError):
        return {}
    return d if isinstance(d, dict) else {}


def _built_from(e: CacheEntry) -> list[str]:
    """The cache folders a map database or dataset says it was built from (its world; a dataset's map database)."""
    meta = _read_json(e.path / "meta.json")
    src = meta.get("source") if isinstance(meta.get("source"), dict) else {}
    inputs = meta.get("inputs") if isinstance(meta.get("inputs"), dict) else {}
    return [v for v in (src.get("root"), inputs.get("root"), src.get("mapdb")) if isinstance(v, str) and v]


def _mark_stale(root: Path, entries: list[CacheEntry]) -> None:
    """Set ``stale`` on worlds of another generator version, then on what was built from a stale or gone world."""
    from kitti_lang.synth.build import GENERATOR_VERSION

    stale: dict[Path, str] = {}
    for e in entries:
        if e.state == "entry" and e.kind in ("twins", "towns"):
            gens = {_read_json(j).get("generator") for j in e.path.glob("sequences/*/synth.json")}
            if gens != {GENERATOR_VERSION}:
                old = ", ".join(sorted(str(g) for g in gens))
                e.stale = f"stale: generator {old} (this code writes {GENERATOR_VERSION})"
                stale[e.path.resolve()] = e.stale
    for kind in ("mapdb", "datasets"):  # a dataset names its map database, which names its world
        for e in entries:
            if e.state != "entry" or e.kind != kind:
                continue
            for src in _built_from(e):
                sp = Path(src).resolve()
                if sp in stale:
                    e.stale = f"stale: built from {sp.relative_to(root.resolve()).as_posix()}, which is stale"
                elif sp.is_relative_to(root.resolve()) and not sp.exists():
                    e.stale = f"stale: built from {sp.relative_to(root.resolve()).as_posix()}, which is gone"
                if e.stale:
                    stale[e.path.resolve()] = e.stale
                    break


def scan_cache(root: Path, older_than: float = 0.0, stale_only: bool = False) -> list[CacheEntry]:
    """Every entry under ``root`` (kind folders one level down; ``poses/<method>/`` files two levels down).

    ``removable`` says what ``--clean`` removes: entries not modified for ``older_than`` days (with
    ``stale_only``, only the stale ones among them) and build folders whose process is gone.
    """
    from kitti_lang.synth.writer import _pid_alive

    check_older_than(older_than)
    now = time.time()
    out: list[CacheEntry] = []

    def add(p: Path, kind: str, state: str) -> None:
        e = CacheEntry(p, kind, state, _size(p), _age_days(p, now))
        if state == "entry":
            e.removable = e.age_days >= older_than
        elif state == "tmp":
            pid = _tmp_pid(p.name)
            if pid is not None:
                e.removable = not _pid_alive(pid) and e.age_days >= older_than
                e.why = f"build of process {pid}" + (" (running)" if _pid_alive(pid) else " (gone)")
            else:
                e.removable = e.age_days >= max(older_than, TMP_GRACE_DAYS)
                e.why = "unfinished build" + ("" if e.removable else f" (kept until {TMP_GRACE_DAYS:g} day old)")
        else:
            e.why = "not written by kitti-lang: left alone"
        out.append(e)

    for top in sorted(root.iterdir()):
        if top.name not in KINDS or top.is_symlink() or not top.is_dir():
            add(top, "", "foreign")
            continue
        if top.name == "poses":
            for method in sorted(top.iterdir()):
                if method.is_symlink() or not method.is_dir():
                    add(method, "poses", "foreign")
                    continue
                for f in sorted(method.iterdir()):
                    ok = f.is_file() and not f.is_symlink()
                    state = ("entry" if ok and _NPZ.match(f.name) else "tmp" if ok and _TMP_NPZ.match(f.name)
                             else "foreign")
                    add(f, "poses", state)
            continue
        for p in sorted(top.iterdir()):
            if _is_own_entry(top.name, p):
                add(p, top.name, "entry")
            elif p.is_dir() and not p.is_symlink() and _TMP_DIR.match(p.name):
                add(p, top.name, "tmp")
            else:
                add(p, top.name, "foreign")
    _mark_stale(root, out)
    if stale_only:
        for e in out:
            if e.state == "entry" and not e.stale:
                e.removable = False
    return out


def remove(entry: CacheEntry) -> None:
    """Remove one recognised entry (never a foreign one)."""
    if entry.state == "foreign":
        raise ConfigError(f"{entry.path}: not a kitti-lang cache entry; refusing to remove it")
    if entry.path.is_dir() and not entry.path.is_symlink():
        shutil.rmtree(entry.path)
    else:
        entry.path.unlink()
