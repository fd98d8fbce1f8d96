"""Build the registered semantic point database of a sequence (the paper's "database of registered points
with semantics", Sec. IV-A.b).

Pipeline, per scan (in worker threads; numpy releases the GIL in the heavy steps):
range filter in the scan frame -> drop ``settings.drop_classes`` (moving objects, outliers) -> transform
with the pose source's ``velo2world`` -> 64-bit voxel key (position + class, :mod:`kitti_lang.mapdb.keys`).
Per chunk of scans: ``np.unique`` with counts, i.e. (voxel, class) -> number of points. The counts are
accumulated per tile (so memory follows the map, not the number of scans), and at the end each voxel
gets its **majority** class (not open3d's mean of label ids) and becomes one point at the voxel centre.

Output (a folder of memory-mappable ``.npy`` files plus ``meta.json``, see :mod:`kitti_lang.mapdb.store`)
goes into ``cache_dir()/mapdb/<seq>-<poses>-<hash>/``; the hash covers the inputs (scan and label files,
poses, frames) and the settings. It is written to a temporary folder and renamed into place, so an
interrupted build leaves nothing that is later read, and a rebuild with the same inputs is a cache hit.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from datetime import datetime, UTC
from pathlib import Path
from collections.abc import Callable, Iterable, Sequence

import numpy as np

from kitti_lang.config import cache_dir, stable_hash
from kitti_lang.errors import DataError, KittiLangError
from kitti_lang.mapdb.keys import COMPACT_CLASS_IDS, VoxelKeys, compact_class_lut, known_class_mask
from kitti_lang.mapdb.settings import MapDBSettings

DB_FORMAT = "kitti-lang/mapdb-1"
Progress = Callable[[int, int, str], None]
# loader(frame) -> (points (N, >=3) float32 in the scan frame, SemanticKITTI class (N,) uint16 or None)
Loader = Callable[[int], tuple[np.ndarray, "np.ndarray | None"]]

ARRAYS = ("xyz", "cls", "hits", "zrel", "col_start", "col_xy", "tile_keys", "tile_pt", "tile_col",
          "velo2world", "frames", "zref")


def default_db_root() -> Path:
    """Where databases are cached: ``cache_dir()/mapdb`` ($KITTI_LANG_CACHE, else ~/.cache/kitti-lang)."""
    return cache_dir() / "mapdb"


# ---------------------------------------------------------------------------------------------------------
# per scan / per chunk
@dataclass
class _ChunkStats:
    points_in: int = 0
    points_range: int = 0  # removed by the range filter
    points_dropped_class: int = 0
    points_out_of_bounds: int = 0
    points_unknown_class: int = 0
    points_kept: int = 0

    def add(self, o: "_ChunkStats") -> None:
        for k in self.__dataclass_fields__:
            setattr(self, k, getattr(self, k) + getattr(o, k))


class _ScanKeyer:
    """Turns one scan into voxel keys; shared read-only by the worker threads."""

    DROPPED = 255  # compact class marking a dropped class in the combined lookup table

    def __init__(self, settings: MapDBSettings):
        self.s = settings
        self.vk = VoxelKeys(settings.voxel_size, settings.tile_bits)
        self.lut = compact_class_lut()  # SemanticKITTI id -> compact class, or DROPPED
        self.lut[list(settings.drop_classes)] = self.DROPPED
        self.known = known_class_mask()

    def keys(self, points: np.ndarray, sem: np.ndarray | None, velo2world: np.ndarray,
             st: _ChunkStats) -> np.ndarray:
        """int64 voxel keys of the points that pass the filters (see :mod:`kitti_lang.mapdb.keys`)."""
        n = len(points)
        st.points_in += n
        x, y, z = np.ascontiguousarray(points[:, :3].T, dtype=np.float32)  # strided columns are ~10x slower
        r2 = x * x
        r2 += y * y
        r2 += z * z
        keep = (r2 >= np.float32(self.s.min_range ** 2)) & (r2 <= np.float32(self.s.max_range ** 2))
        st.points_range += n - int(np.count_nonzero(keep))
        if sem is None:
            cls = np.full(n, self.lut[0], np.uint8)
        else:
            cls = self.lut[sem]
            dropc = cls == self.DROPPED
            st.points_dropped_class += int(np.count_nonzero(dropc & keep))
            keep &= ~dropc
            st.points_unknown_class += int(np.count_nonzero(keep & ~self.known[sem]))
        # every point is transformed and keyed, the filters apply once at the end (one compress of the keys).
        # world = R p + t per axis, in voxel units (BLAS is slow and erratic for (N, 3) x (3, 3)).
        R = velo2world[:3, :3].astype(np.float32)
        t = velo2world[:3, 3].astype(np.float32)
        inv = np.float32(1.0 / self.s.voxel_size)
        q = []
        for i in range(3):
            w = x * (R[i, 0] * inv)
            w += y * (R[i, 1] * inv)
            w += z * (R[i, 2] * inv)
            w += t[i] * inv
            np.floor(w, out=w)
            q.append(w)
        ix, iy, iz, ok = self.vk.offset_index(*q)
        if not ok[keep].all():
            st.points_out_of_bounds += int(np.count_nonzero(keep & ~ok))
            keep &= ok
        key = self.vk.pack(ix, iy, iz, cls)[keep]
        st.points_kept += len(key)
        return key


def _chunk(keyer: _ScanKeyer, loader: Loader, frames: Sequence[int], velo2world: np.ndarray):
    st = _ChunkStats()
    parts = []
    for f in frames:
        pts, sem = loader(int(f))
        parts.append(keyer.keys(pts, sem, velo2world[int(f)], st))
    keys = np.concatenate(parts) if parts else np.zeros(0, np.int64)
    uk, cnt = np.unique(keys, return_counts=True)
    return uk, cnt.astype(np.uint32), st


# ---------------------------------------------------------------------------------------------------------
# accumulation per tile
def _reduce_sorted(keys: np.ndarray, counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Sum counts of equal keys; keys must be sorted."""
    if len(keys) == 0:
        return keys, counts
    start = np.flatnonzero(np.r_[True, keys[1:] != keys[:-1]])
    return keys[start], np.add.reduceat(counts, start).astype(np.uint32)


def _merge(parts: list[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, np.ndarray]:
    if len(parts) == 1:
        return parts[0]
    k = np.concatenate([p[0] for p in parts])
    c = np.concatenate([p[1] for p in parts])
    o = np.argsort(k, kind="stable")
    return _reduce_sorted(k[o], c[o])


class _TileAccumulator:
    """(voxel, class) -> count, kept per tile as a short list of sorted runs, merged when it grows."""

    MAX_PARTS = 4

    def __init__(self, tile_shift: int):
        self.shift = tile_shift
        self.tiles: dict[int, list[tuple[np.ndarray, np.ndarray]]] = {}
        self.entries = 0

    def add(self, keys: np.ndarray, counts: np.ndarray) -> None:
        if len(keys) == 0:
            return
        t = keys >> self.shift
        b = np.flatnonzero(t[1:] != t[:-1]) + 1
        starts = np.r_[0, b]
        ends = np.r_[b, len(keys)]
        for tk, a, e in zip(t[starts].tolist(), starts.tolist(), ends.tolist()):
            parts = self.tiles.setdefault(tk, [])
            parts.append((keys[a:e].copy(), counts[a:e].copy()))
            self.entries += e - a
            if len(parts) >= self.MAX_PARTS:
                before = sum(len(p[0]) for p in parts)
                merged = _merge(parts)
                self.entries += len(merged[0]) - before
                self.tiles[tk] = [merged]

    def drain(self, batch_entries: int = 2_000_000) -> Iterable[tuple[np.ndarray, np.ndarray]]:
        """Yield (keys, counts), globally sorted, in batches of whole tiles; empties the accumulator."""
        ks, cs, n = [], [], 0
        for tk in sorted(self.tiles):
            k, c = _merge(self.tiles.pop(tk))
            ks.append(k)
            cs.append(c)
            n += len(k)
            if n >= batch_entries:
                yield np.concatenate(ks), np.concatenate(cs)
                ks, cs, n = [], [], 0
        if ks:
            yield np.concatenate(ks), np.concatenate(cs)
        self.entries = 0


def majority_vote(keys: np.ndarray, counts: np.ndarray, class_bits: int) -> tuple[np.ndarray, np.ndarray]:
    """For sorted unique (voxel << class_bits | class) keys with counts: one key per voxel with the most
    counted class (ties: the lowest compact class), and the voxel's total count."""
    vox = keys >> class_bits
    start = np.flatnonzero(np.r_[True, vox[1:] != vox[:-1]])
    size = np.diff(np.r_[start, len(keys)])
    maxc = np.maximum.reduceat(counts, start)
    cand = np.flatnonzero(counts == np.repeat(maxc, size))
    grp = np.repeat(np.arange(len(start)), size)[cand]
    first = cand[np.r_[True, grp[1:] != grp[:-1]]]
    return keys[first], np.add.reduceat(counts.astype(np.int64), start)


# ---------------------------------------------------------------------------------------------------------
@dataclass
class BuildPlan:
    """What a build reads: the frames, their poses, how to load them, and what identifies the inputs."""

    seq: str
    poses: str
    frames: np.ndarray  # frames to register, sorted
    velo2world: np.ndarray  # (n_frames, 4, 4) for every frame of the sequence (NaN where unknown)
    loader: Loader
    inputs: dict  # JSON-ready description of the inputs, hashed into the cache key
    source: dict = field(default_factory=dict)  # SourceInfo.as_dict() or similar
    frame_notes: dict = field(default_factory=dict)  # counts of frames skipped and why


def db_key(plan: BuildPlan, settings: MapDBSettings) -> str:
    return stable_hash({"format": DB_FORMAT, "inputs": plan.inputs, "settings": settings.model_dump(mode="json")})


def db_dirname(plan: BuildPlan, settings: MapDBSettings) -> str:
    return f"{plan.seq}-{plan.poses}-{db_key(plan, settings)}"


def db_path(plan: BuildPlan, settings: MapDBSettings | None = None, db_root: str | Path | None = None) -> Path:
    """Where the database of a plan lives (whether or not it is built yet: see ``is_built``)."""
    db_root = Path(db_root) if db_root is not None else default_db_root()
    return db_root / db_dirname(plan, settings or MapDBSettings())


def is_built(path: str | Path) -> bool:
    return (Path(path) / "meta.json").is_file()


def _zref_raster(xy_min: np.ndarray, xy_max: np.ndarray, traj: np.ndarray, res: float):
    """LiDAR height of the nearest recorded pose, on a raster covering the map."""
    from scipy.spatial import cKDTree

    origin = np.floor(xy_min / res) * res - res
    shape = (np.ceil((xy_max - origin) / res).astype(int) + 2)[::-1]  # (rows: y, cols: x)
    gy, gx = np.meshgrid(origin[1] + (np.arange(shape[0]) + 0.5) * res, origin[0] + (np.arange(shape[1]) + 0.5) * res,
                         indexing="ij")
    _, idx = cKDTree(traj[:, :2]).query(np.stack([gx.ravel(), gy.ravel()], 1), workers=-1)
    return traj[idx, 2].astype(np.float32).reshape(shape), origin


def zref_lookup(zref: np.ndarray, origin: np.ndarray, res: float, xy: np.ndarray) -> np.ndarray:
    c = np.clip(np.floor((xy[:, 0] - origin[0]) / res).astype(np.int64), 0, zref.shape[1] - 1)
    r = np.clip(np.floor((xy[:, 1] - origin[1]) / res).astype(np.int64), 0, zref.shape[0] - 1)
    return zref[r, c]


def build_from_plan(plan: BuildPlan, settings: MapDBSettings | None = None, *, db_root: str | Path | None = None,
          force: bool = False, workers: int = 2, chunk_scans: int = 32, progress: Progress | None = None) -> Path:
    """Build (or find in the cache) the database for a plan; returns its folder."""
    settings = settings or MapDBSettings()
    db_root = Path(db_root) if db_root is not None else default_db_root()
    final = db_path(plan, settings, db_root)
    if is_built(final) and not force:
        return final
    frames = np.asarray(plan.frames, np.int64)
    if len(frames) == 0:
        raise DataError(plan.inputs.get("velodyne", plan.seq), "no frames to register (check --frames and that the "
                        "frames have scans, labels and poses)")
    db_root.mkdir(parents=True, exist_ok=True)
    _clean_stale_tmp(db_root)
    tmp = Path(tempfile.mkdtemp(prefix=f".tmp-{final.name}-{os.getpid()}-", dir=db_root))
    try:
        meta = _build_into(tmp, plan, frames, settings, workers, chunk_scans, progress)
        meta["key"] = db_key(plan, settings)
        _write_json(tmp / "meta.json", meta)  # written last: a folder without meta.json is never opened
        if force and final.exists():
            shutil.rmtree(final)
        try:
            os.rename(tmp, final)
        except OSError:
            if (final / "meta.json").is_file():  # another process finished the same build first
                shutil.rmtree(tmp, ignore_errors=True)
            else:
                raise
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return final


def _build_into(out: Path, plan: BuildPlan, frames: np.ndarray, settings: MapDBSettings, workers: int,
                chunk_scans: int, progress: Progress | None) -> dict:
    """Register the scans of ``frames``, vote each voxel's class, and write the arrays into ``out``; returns the
    database's meta (without its key)."""
    t0 = time.perf_counter()
    keyer = _ScanKeyer(settings)
    vk = keyer.vk
    acc, stats = _register(plan, frames, keyer, workers, chunk_scans, progress)
    t_reg = time.perf_counter() - t0
    keys, hits = _vote(acc, plan, settings, progress)
    del acc
    xyz, cls = _voxel_points(keys, vk)
    # terrain-following height: z relative to the LiDAR of the nearest recorded pose
    traj = plan.velo2world[frames][:, :3, 3]
    zref, zorigin = _zref_raster(xyz[:, :2].min(0).astype(np.float64), xyz[:, :2].max(0).astype(np.float64), traj,
                                 settings.zref_resolution)
    zrel = (xyz[:, 2] - zref_lookup(zref, zorigin, settings.zref_resolution, xyz)).astype(np.float32)
    layout = _columns_and_tiles(keys, xyz, vk)
    del keys
    arrays = {"xyz": xyz, "cls": cls.astype(np.uint16), "hits": hits, "zrel": zrel, **layout,
              "velo2world": plan.velo2world.astype(np.float64), "frames": frames, "zref": zref}
    for name, a in arrays.items():
        np.save(out / f"{name}.npy", np.ascontiguousarray(a))
    t_total = time.perf_counter() - t0
    lo, hi = xyz.min(0), xyz.max(0)
    classes, ccount = np.unique(cls, return_counts=True)
    n_cols, n_tiles = len(layout["col_start"]) - 1, len(layout["tile_keys"])
    return {
        "format": DB_FORMAT,
        "complete": True,
        "created": datetime.now(UTC).isoformat(timespec="seconds"),
        "seq": plan.seq,
        "poses": plan.poses,
        "source": plan.source,
        "inputs": plan.inputs,
        "settings": settings.model_dump(mode="json"),
        "frames": {"used": int(len(frames)), "first": int(frames[0]), "last": int(frames[-1]), **plan.frame_notes},
        **({"geometry_only": True} if settings.geometry_only else {}),
        "stats": {
            **{k: int(v) for k, v in stats.__dict__.items()},
            "voxels": int(len(xyz)), "columns": int(n_cols), "tiles": int(n_tiles),
            "classes": {int(c): int(k) for c, k in zip(classes, ccount)},
            "register_s": round(t_reg, 3), "build_s": round(t_total, 3),
            "scans_per_s": round(len(frames) / max(t_total, 1e-9), 1),
        },
        "bounds": {"min": [float(v) for v in lo], "max": [float(v) for v in hi]},
        "tile_size_m": settings.tile_size,
        "zref": {"origin": [float(v) for v in zorigin], "resolution": settings.zref_resolution,
                 "shape": list(zref.shape)},
        "arrays": list(arrays),
    }


def _register(plan: BuildPlan, frames: np.ndarray, keyer: _ScanKeyer, workers: int, chunk_scans: int,
              progress: Progress | None) -> tuple[_TileAccumulator, _ChunkStats]:
    """The voxel keys of every scan of ``frames`` (world frame), counted per tile, in chunks of ``chunk_scans``
    on ``workers`` threads (a bounded look-ahead keeps memory flat); and the filter statistics."""
    acc = _TileAccumulator(keyer.vk.s_tx)
    stats = _ChunkStats()
    chunks = [frames[i:i + chunk_scans] for i in range(0, len(frames), chunk_scans)]
    what = f"registering {len(frames)} scans"
    done = 0
    if progress:
        progress(0, len(frames), what)
    with ThreadPoolExecutor(max_workers=max(1, workers)) as ex:
        it = iter(chunks)
        pending = []  # (future, number of frames), in submission order
        for c in it:
            pending.append((ex.submit(_chunk, keyer, plan.loader, c, plan.velo2world), len(c)))
            if len(pending) >= max(1, workers) + 1:
                break
        while pending:
            fut, nf = pending.pop(0)
            uk, cnt, st = fut.result()
            nxt = next(it, None)
            if nxt is not None:
                pending.append((ex.submit(_chunk, keyer, plan.loader, nxt, plan.velo2world), len(nxt)))
            acc.add(uk, cnt)
            stats.add(st)
            done += nf
            if progress:
                progress(done, len(frames), what)
    return acc, stats


def _vote(acc: _TileAccumulator, plan: BuildPlan, settings: MapDBSettings,
          progress: Progress | None) -> tuple[np.ndarray, np.ndarray]:
    """Majority vote per voxel, tile by tile: the sorted voxel keys (with their winning class) and hit counts."""
    keys_out, hits_out = [], []
    n_entries, voted = max(acc.entries, 1), 0
    for k, c in acc.drain():
        voted += len(k)
        if progress:
            progress(min(voted, n_entries), n_entries, "majority vote per voxel")
        wk, h = majority_vote(k, c, 6)
        if settings.min_hits > 1:
            m = h >= settings.min_hits
            wk, h = wk[m], h[m]
        keys_out.append(wk)
        hits_out.append(np.minimum(h, 65535).astype(np.uint16))
    if progress:
        progress(n_entries, n_entries, "majority vote per voxel")
    keys = np.concatenate(keys_out) if keys_out else np.zeros(0, np.int64)
    if len(keys) == 0:
        raise DataError(plan.inputs.get("velodyne", plan.seq), "no points left after the range and class filters")
    return keys, np.concatenate(hits_out)


def _voxel_points(keys: np.ndarray, vk) -> tuple[np.ndarray, np.ndarray]:
    """Voxel centres (float32) and SemanticKITTI class ids of ``keys``, unpacked in slices (bounded temporaries)."""
    xyz = np.empty((len(keys), 3), np.float32)
    cls = np.empty(len(keys), np.uint16)
    for a in range(0, len(keys), 1 << 22):
        ix, iy, iz, ccls = vk.unpack(keys[a:a + (1 << 22)])
        xyz[a:a + len(ix)] = vk.centres(ix, iy, iz)
        cls[a:a + len(ix)] = COMPACT_CLASS_IDS[ccls]
    return xyz, cls


def _columns_and_tiles(keys: np.ndarray, xyz: np.ndarray, vk) -> dict[str, np.ndarray]:
    """The index arrays of the sorted voxels: where each column (same x, y) and each tile starts."""
    colk = keys >> vk.s_lx
    col_start = np.flatnonzero(np.r_[True, colk[1:] != colk[:-1]])
    del colk
    col_xy = xyz[col_start, :2].copy()
    tk = keys >> vk.s_tx
    tile_pt = np.flatnonzero(np.r_[True, tk[1:] != tk[:-1]])
    tile_keys = tk[tile_pt]
    del tk
    tile_col = np.searchsorted(col_start, tile_pt)
    n = len(xyz)
    return {"col_start": np.r_[col_start, n].astype(np.int64), "col_xy": col_xy,
            "tile_keys": tile_keys.astype(np.int64), "tile_pt": np.r_[tile_pt, n].astype(np.int64),
            "tile_col": np.r_[tile_col, len(col_start)].astype(np.int64)}


def _write_json(path: Path, obj: dict) -> None:
    with open(path, "w") as f:
        json.dump(obj, f, indent=1, sort_keys=False)
        f.flush()
        os.fsync(f.fileno())


def _clean_stale_tmp(db_root: Path) -> None:
    """Remove temporary folders of builds whose process is gone (interrupted builds)."""
    for d in db_root.glob(".tmp-*"):
        try:
            pid = int(d.name.rsplit("-", 2)[-2])
        except (ValueError, IndexError):
            continue
        if pid == os.getpid():
            continue
        try:
            os.kill(pid, 0)  # signal 0: only asks whether the process exists
        except ProcessLookupError:
            shutil.rmtree(d, ignore_errors=True)
        except PermissionError:
            pass


# ---------------------------------------------------------------------------------------------------------
# KITTI-layout sequences (real KITTI, twins, towns)
def _frames_of(seq, frames: slice | Sequence[int] | np.ndarray | None) -> np.ndarray:
    allf = np.arange(seq.n_frames)
    if frames is None:
        return allf
    if isinstance(frames, slice):
        return allf[frames]
    sel = np.asarray(frames, np.int64)
    bad = sel[(sel < 0) | (sel >= seq.n_frames)]
    if len(bad):
        raise KittiLangError(f"frame {int(bad[0])} is outside sequence {seq.seq} (0..{seq.n_frames - 1})")
    return np.unique(sel)


def _file_sig(p: Path) -> list:
    """Size, mtime, inode and ctime: a file rewritten in place with the same size and a restored mtime still
    changes its ctime (which no tool can set back), so the database is not a stale hit."""
    st = p.stat()
    return [st.st_size, st.st_mtime_ns, st.st_ino, st.st_ctime_ns]


def plan_for_sequence(seq, poses: str = "gt", frames: slice | Sequence[int] | None = None,
                      settings: MapDBSettings | None = None, source_info=None) -> BuildPlan:
    """Which frames of a :class:`~kitti_lang.data.kitti.KittiSequence` go into its database, with what poses."""
    settings = settings or MapDBSettings()
    velo2world = np.asarray(seq.velo2world(poses), np.float64)
    sel = _frames_of(seq, frames)
    present = np.intersect1d(sel, seq.frames)
    notes = {"requested": int(len(sel)), "missing_scan": int(len(sel) - len(present))}
    ok = np.isfinite(velo2world[present]).all(axis=(1, 2))
    notes["no_pose"] = int(np.count_nonzero(~ok))
    present = present[ok]
    labelled = np.array([seq.has_labels(f) for f in present], dtype=bool)
    notes["unlabelled"] = int(np.count_nonzero(~labelled))
    if settings.geometry_only:  # every frame registered from its geometry alone: no label file is read
        notes["geometry_only"] = True
        notes["labels_not_read"] = int(np.count_nonzero(labelled))
        notes["unlabelled_registered"] = notes.pop("unlabelled")
        labelled[:] = False
    if settings.unlabelled_frames == "error" and not labelled.all():
        raise DataError(seq.label_path(int(present[~labelled][0])), "label file not found (unlabelled_frames='error')")
    if settings.unlabelled_frames == "skip":
        if len(present) and not labelled.any():
            raise DataError(seq.labels_dir, "no SemanticKITTI label files for the selected frames; the map needs "
                            "labels (set unlabelled_frames='include' to build an unlabelled map)")
        present = present[labelled]
        labelled = labelled[labelled]
    lab = {int(f): bool(h) for f, h in zip(present, labelled)}

    def load(f: int):
        from kitti_lang.data.kitti import read_labels, read_scan

        pts = read_scan(seq.scan_path(f))
        if not lab.get(f, False):
            return pts, None
        return pts, read_labels(seq.label_path(f), len(pts))[0]

    sigs = [[int(f), *_file_sig(seq.scan_path(f)), *(_file_sig(seq.label_path(f)) if lab[int(f)] else [])] for f in present]
    src = source_info.as_dict() if source_info is not None else {}
    inputs = {
        "seq": seq.seq,
        "root": str(Path(seq.root).resolve()),
        "kind": src.get("kind", "kitti"),
        "poses": poses,
        "frames": stable_hash([int(f) for f in present]),
        "files": stable_hash(sigs),
        "velo2world": hashlib.sha256(np.ascontiguousarray(velo2world[present]).tobytes()).hexdigest()[:16],
        "velodyne": str(seq.velodyne_dir),
    }
    return BuildPlan(seq=seq.seq, poses=poses, frames=present, velo2world=velo2world, loader=load, inputs=inputs,
                     source=src, frame_notes=notes)


def build_db(seq, poses: str = "gt", frames: slice | Sequence[int] | None = None,
             settings: MapDBSettings | None = None, *, source_info=None, db_root: str | Path | None = None,
             force: bool = False, workers: int = 2, progress: Progress | None = None) -> Path:
    """Build the database of a sequence (or find it in the cache) and return its folder.

    ``poses``: ``gt``, ``semantickitti`` or ``kiss-icp`` (:meth:`KittiSequence.velo2world`); ``frames``: a
    slice over frame numbers (e.g. ``slice(0, 500, 2)``) or a list; ``source_info``: the
    :class:`~kitti_lang.sources.SourceInfo` of ``open_sequence``, recorded in ``meta.json``."""
    plan = plan_for_sequence(seq, poses, frames, settings, source_info)
    return build_from_plan(plan, settings, db_root=db_root, force=force, workers=workers, progress=progress)
