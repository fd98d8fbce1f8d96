"""Open and query a registered semantic point database at any planar pose.

On disk (one folder, written by :mod:`kitti_lang.mapdb.build`; every array is a ``.npy`` file, the big ones
memory-mapped on open, so only the tiles a query touches are read into RAM)::

    meta.json        inputs, settings, pose source, data source kind, stats, bounds
    xyz.npy          (N, 3) float32 world voxel centres, sorted by tile (row-major), column, height
    cls.npy          (N,)   uint16  SemanticKITTI class (majority vote of the voxel)
    hits.npy         (N,)   uint16  points that fell in the voxel over all scans (clipped at 65535)
    zrel.npy         (N,)   float32 height relative to the LiDAR of the nearest recorded pose (ground ~ -1.73)
    col_start.npy    (C+1,) int64   first point of each column (points sharing x, y)
    col_xy.npy       (C, 2) float32 world x, y of each column
    tile_keys.npy    (T,)   int64   tile key (ty << bits | tx), sorted; tile_pt/tile_col (T+1,) offsets
    velo2world.npy   (F, 4, 4) the pose source's LiDAR poses for every frame of the sequence
    frames.npy       the frames registered; zref.npy the height reference raster

Heights: a query returns z as ``zrel`` (terrain-following, like the z of a raw scan: the ground is at about
-1.73 m on KITTI), which is what the BEV's height rule (:class:`~kitti_lang.bev.spec.HeightRule`) reads.

The replay calls :meth:`MapDB.bev` every step. It does not project every 3-D point: per column it keeps
only the highest-priority channel that passes the height rule (computed once per taxonomy and height rule;
exactly what projecting all points would give, because all points of a column share x, y), then
transforms the columns of the tiles under the window with one affine map and scatters their scores.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from kitti_lang.bev.project import channel_scores, occupancy_from_scores, occupancy_scores
from kitti_lang.bev.spec import BevSpec, HeightRule
from kitti_lang.data.labels import CHANNEL_INDEX, Taxonomy, default_taxonomy
from kitti_lang.errors import DataError, KittiLangError
from kitti_lang.frames import se3_to_se2, world2ego_points_2d
from kitti_lang.mapdb.build import ARRAYS, DB_FORMAT
from kitti_lang.mapdb.keys import XY_BITS, VoxelKeys
from kitti_lang.mapdb.settings import MapDBSettings

MMAP_ARRAYS = ("xyz", "cls", "hits", "zrel", "col_start", "col_xy")


@dataclass
class _ColumnIndex:
    """Columns that can change a BEV, for one (taxonomy, height rule): float64 x, y, score, per-tile offsets."""

    x: np.ndarray
    y: np.ndarray
    score: np.ndarray
    tile_off: np.ndarray
    back: np.ndarray  # score -> output value


class MapDB:
    """A registered semantic point database (see module docstring). Open with :meth:`open` or
    :meth:`for_sequence`; query with :meth:`query`, :meth:`bev`, :meth:`occupancy`.

    Queries reuse scratch buffers: use one ``MapDB`` per thread (opening is cheap; the arrays are shared
    through the page cache). Separate processes may open the same database."""

    def __init__(self, path: Path, meta: dict, arrays: dict[str, np.ndarray]):
        self.path = Path(path)
        self.meta = meta
        self.settings = MapDBSettings(**meta["settings"])
        self._a = arrays
        self._vk = VoxelKeys(self.settings.voxel_size, self.settings.tile_bits)
        self._columns: dict[tuple, _ColumnIndex] = {}
        self._bufs: tuple[np.ndarray, ...] = ()
        self._last_ranges: tuple | None = None  # (pose and spec, tile_ranges) of the last query

    # ---- opening -----------------------------------------------------------------------------------------
    @classmethod
    def open(cls, path: str | Path) -> "MapDB":
        path = Path(path)
        mfile = path / "meta.json"
        if not mfile.is_file():
            raise DataError(path, "not a map database (no meta.json; an interrupted build leaves none): "
                            "rebuild it with `kitti-lang build-db`")
        try:
            meta = json.loads(mfile.read_text())
        except (OSError, json.JSONDecodeError) as e:
            raise DataError(mfile, f"cannot read ({e}); delete the folder and rebuild") from None
        if meta.get("format") != DB_FORMAT or not meta.get("complete"):
            raise DataError(mfile, f"format {meta.get('format')!r} is not {DB_FORMAT!r} or the build is incomplete; "
                            "delete the folder and rebuild")
        arrays = {}
        for name in ARRAYS:
            f = path / f"{name}.npy"
            if not f.is_file():
                raise DataError(f, "array missing from the map database; delete the folder and rebuild")
            try:
                arrays[name] = np.load(f, mmap_mode="r" if name in MMAP_ARRAYS else None)
            except (OSError, ValueError) as e:
                raise DataError(f, f"cannot read ({e}); delete the folder and rebuild") from None
        return cls(path, meta, arrays)

    @classmethod
    def for_sequence(cls, seq, source_info=None, poses: str = "gt", frames=None,
                     settings: MapDBSettings | None = None, *, db_root=None, workers: int = 2,
                     progress=None) -> "MapDB":
        """The database of ``seq`` (a :class:`~kitti_lang.data.kitti.KittiSequence`, as
        :func:`kitti_lang.sources.open_sequence` gives it with its ``source_info``), built into the cache on first
        use. Opening a sequence (which can build a twin) is the caller's step, not the map database's."""
        from kitti_lang.mapdb.build import build_db

        if isinstance(seq, (str, int)):
            raise TypeError(f"MapDB.for_sequence takes a sequence object (kitti_lang.sources.open_sequence), not the "
                            f"id {seq!r}")
        return cls.open(build_db(seq, poses, frames, settings, source_info=source_info, db_root=db_root,
                                 workers=workers, progress=progress))

    # ---- facts -------------------------------------------------------------------------------------------
    def __len__(self) -> int:
        return len(self._a["cls"])

    def __repr__(self) -> str:
        return (f"MapDB(seq={self.seq!r}, poses={self.poses!r}, source={self.source_kind!r}, "
                f"points={len(self):,}, path={str(self.path)!r})")

    @property
    def seq(self) -> str:
        return self.meta["seq"]

    @property
    def poses(self) -> str:
        return self.meta["poses"]

    @property
    def source_kind(self) -> str:
        return self.meta.get("source", {}).get("kind", self.meta["inputs"].get("kind", "kitti"))

    @property
    def geometry_only(self) -> bool:
        """True for a geometry-only database (every point unlabelled; occupancy BEVs only)."""
        return self.settings.geometry_only

    @property
    def frames(self) -> np.ndarray:
        """Frames registered into the database."""
        return self._a["frames"]

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(x_min, y_min, x_max, y_max) of the map's points in the world plane."""
        lo, hi = self.meta["bounds"]["min"], self.meta["bounds"]["max"]
        return (lo[0], lo[1], hi[0], hi[1])

    def frame_velo2world(self, frame: int) -> np.ndarray:
        T = self._a["velo2world"]
        if not 0 <= int(frame) < len(T):
            raise KittiLangError(f"frame {frame} is outside sequence {self.seq} (0..{len(T) - 1})")
        T = T[int(frame)]
        if not np.isfinite(T).all():
            raise KittiLangError(f"frame {frame} of sequence {self.seq} has no {self.poses} pose")
        return T

    def frame_pose2d(self, frame: int) -> tuple[float, float, float]:
        """Recorded planar pose (x, y, yaw) of a frame under the database's pose source."""
        return se3_to_se2(self.frame_velo2world(frame))

    def points_world(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """All registered points: (xyz (N, 3) float32 world, class (N,) uint16, zrel (N,) float32), memory-mapped."""
        return self._a["xyz"], self._a["cls"], self._a["zrel"]

    def with_classes(self, cls: np.ndarray, note: str = "") -> "MapDB":
        """The same map with other per-point classes (same geometry and index), held in memory: e.g. a map
        with label noise (:func:`kitti_lang.eval.sweep.with_label_noise`). ``note`` goes into its meta."""
        cls = np.asarray(cls)
        if cls.shape != self._a["cls"].shape:
            raise KittiLangError(f"with_classes: expected {self._a['cls'].shape} classes (one per point), got {cls.shape}")
        meta = {**self.meta, "classes_replaced": note or True}
        return MapDB(self.path, meta, {**self._a, "cls": cls.astype(np.uint16)})

    # ---- spatial index -----------------------------------------------------------------------------------
    def tile_ranges(self, x: float, y: float, yaw: float, spec: BevSpec) -> tuple[np.ndarray, np.ndarray]:
        """Tile index ranges ``[lo, hi)`` (one per tile row) whose tiles cover the grid at pose (x, y, yaw).
        The last pose's ranges are kept (read-only): the replay asks twice per pose for a network without
        semantics (its occupancy BEV and the planner's semantic BEV)."""
        last = self._last_ranges
        if last is not None and last[0] == (x, y, yaw, spec):
            return last[1]
        out = self._tile_ranges(x, y, yaw, spec)
        for a in out:
            a.setflags(write=False)
        self._last_ranges = ((x, y, yaw, spec), out)
        return out

    def _tile_ranges(self, x: float, y: float, yaw: float, spec: BevSpec) -> tuple[np.ndarray, np.ndarray]:
        if not all(np.isfinite(v) for v in (x, y, yaw)):
            raise KittiLangError(f"query pose must be finite numbers, got x={x}, y={y}, yaw={yaw}")
        C = spec.window_world(x, y, yaw)
        ts, off = self._vk.tile_size, self._vk.tile_offset
        eps = 1e-6
        ymin, ymax = C[:, 1].min() - eps, C[:, 1].max() + eps
        rows = np.arange(np.floor(ymin / ts), np.floor(ymax / ts) + 1)
        lo_y = np.maximum(rows * ts, ymin)[:, None]
        hi_y = np.minimum((rows + 1) * ts, ymax)[:, None]
        P0, P1 = C, np.roll(C, -1, axis=0)
        dy = (P1[:, 1] - P0[:, 1])[None]
        flat = np.abs(dy) < 1e-12
        with np.errstate(divide="ignore", invalid="ignore"):
            ta = (lo_y - P0[None, :, 1]) / dy
            tb = (hi_y - P0[None, :, 1]) / dy
        t0 = np.where(flat, 0.0, np.maximum(0.0, np.minimum(ta, tb)))
        t1 = np.where(flat, 1.0, np.minimum(1.0, np.maximum(ta, tb)))
        valid = (t0 <= t1) & np.where(flat, (P0[None, :, 1] >= lo_y) & (P0[None, :, 1] <= hi_y), True)
        dx = (P1[:, 0] - P0[:, 0])[None]
        xa, xb = P0[None, :, 0] + t0 * dx, P0[None, :, 0] + t1 * dx
        xmin = np.where(valid, np.minimum(xa, xb), np.inf).min(1) - eps
        xmax = np.where(valid, np.maximum(xa, xb), -np.inf).max(1) + eps
        n_t = 1 << (XY_BITS - self.settings.tile_bits)  # tiles per axis: poses far off the map find nothing
        ty = rows.astype(np.int64) + off
        ok = np.isfinite(xmin)
        tx0 = np.floor(np.where(ok, xmin, 0.0) / ts).astype(np.int64) + off
        tx1 = np.floor(np.where(ok, xmax, 0.0) / ts).astype(np.int64) + off
        ok &= (ty >= 0) & (ty < n_t) & (tx1 >= 0) & (tx0 < n_t)
        ty, tx0, tx1 = ty[ok], np.maximum(tx0[ok], 0), np.minimum(tx1[ok], n_t - 1)
        keys = self._a["tile_keys"]
        lo = np.searchsorted(keys, self._vk.tile_key(tx0, ty))
        hi = np.searchsorted(keys, self._vk.tile_key(tx1 + 1, ty))
        m = hi > lo
        return lo[m], hi[m]

    # ---- queries -----------------------------------------------------------------------------------------
    def query(self, x: float, y: float, yaw: float, spec: BevSpec | None = None, return_index: bool = False):
        """The registered points in the grid of ``spec`` around the (virtual) pose (x, y, yaw).

        Returns ``(points_ego (N, 3) float32, class_id (N,) uint16)``: x forward, y left, z = height relative to
        the LiDAR (ground ~ -1.73 m). All heights are returned; the BEV's height rule is applied by
        :func:`kitti_lang.bev.project_labels`. ``return_index`` adds the points' indices in the database."""
        spec = spec or BevSpec()
        lo, hi = self.tile_ranges(x, y, yaw, spec)
        tp = self._a["tile_pt"]
        ranges = list(zip(tp[lo].tolist(), tp[hi].tolist()))

        def gather(a):
            return np.concatenate([a[i:j] for i, j in ranges]) if ranges else a[:0]

        pw = gather(self._a["xyz"])
        X, Y = pw[:, 0].astype(np.float64), pw[:, 1].astype(np.float64)
        # cheap superset first (the affine grid map, a hair of tolerance), then the exact window test
        M, o = spec.world_to_rowcol_affine(x, y, yaw)
        tol = 1e-6
        r = X * M[0, 0]
        r += Y * M[1, 0]
        r += o[0]
        c = X * M[0, 1]
        c += Y * M[1, 1]
        c += o[1]
        sel = np.flatnonzero((r > -tol) & (r < spec.rows + tol) & (c > -tol) & (c < spec.cols + tol))
        exy = world2ego_points_2d(np.stack([X[sel], Y[sel]], 1), x, y, yaw)
        m = spec.in_window(exy)
        sel = sel[m]
        pts = np.empty((len(sel), 3), np.float32)
        pts[:, :2] = exy[m]
        pts[:, 2] = gather(self._a["zrel"])[sel]
        cl = gather(self._a["cls"])[sel]
        if return_index:
            idx = np.concatenate([np.arange(i, j) for i, j in ranges]) if ranges else np.zeros(0, np.int64)
            return pts, cl, idx[sel]
        return pts, cl

    def _column_index(self, kind: str, key: tuple, score_fn, back: np.ndarray, drop_upto: int) -> _ColumnIndex:
        """Per column, the max over its points of ``score_fn(slice) -> uint8`` (computed in blocks of columns
        so that temporaries stay small); columns scoring ``<= drop_upto`` cannot change an image and go."""
        ci = self._columns.get((kind, key))
        if ci is not None:
            return ci
        cs = np.asarray(self._a["col_start"])
        n_col = len(cs) - 1
        col = np.zeros(n_col, np.uint8)
        step = 1 << 20
        for c0 in range(0, n_col, step):
            c1 = min(n_col, c0 + step)
            a, b = int(cs[c0]), int(cs[c1])
            col[c0:c1] = np.maximum.reduceat(score_fn(slice(a, b)), cs[c0:c1] - a)
        keep = col > drop_upto
        tile_off = np.r_[0, np.cumsum(keep)][self._a["tile_col"]]
        xy = self._a["col_xy"]
        ci = _ColumnIndex(np.ascontiguousarray(xy[keep, 0], np.float64), np.ascontiguousarray(xy[keep, 1], np.float64),
                          col[keep], tile_off, back)
        self._columns[(kind, key)] = ci
        return ci

    def _semantic_columns(self, taxonomy: Taxonomy, height: HeightRule) -> _ColumnIndex:
        key = (taxonomy.priority, tuple(sorted(taxonomy.channel_of.items())), height)
        lut = taxonomy.class_to_channel_lut
        s_of, back = channel_scores(taxonomy)
        zmin, zmax = height.z_min, height.z_max_per_channel()  # float64 bounds: same test as HeightRule.keep

        def score(sl):
            ch = lut[self._a["cls"][sl]]
            z = self._a["zrel"][sl]
            return np.where((z >= zmin) & (z <= zmax[ch]), s_of[ch], 0).astype(np.uint8)

        # columns that can only make a cell "unlabelled" change nothing when unlabelled ranks last
        drop = int(s_of[CHANNEL_INDEX["unlabelled"]]) if taxonomy.priority[-1] == "unlabelled" else 0
        return self._column_index("semantic", key, score, back, drop)

    def _occupancy_columns(self, spec: BevSpec) -> _ColumnIndex:
        key = (spec.height.z_min, spec.height.z_max, spec.ground_z, spec.obstacle_height)
        return self._column_index("occupancy", key, lambda sl: occupancy_scores(self._a["zrel"][sl], spec),
                                  np.arange(3, dtype=np.uint8), 0)

    def _scatter(self, ci: _ColumnIndex, x: float, y: float, yaw: float, spec: BevSpec) -> np.ndarray:
        lo, hi = self.tile_ranges(x, y, yaw, spec)
        a, b = ci.tile_off[lo], ci.tile_off[hi]
        n = int((b - a).sum())
        if not self._bufs or len(self._bufs[0]) < n:
            cap = int(n * 1.5) + 1024
            self._bufs = (*(np.empty(cap, np.float64) for _ in range(5)), np.empty(cap, np.uint8))
        xb, yb, rb, cb, tb, sb = (buf[:n] for buf in self._bufs)
        pos = 0
        for ai, bi in zip(a.tolist(), b.tolist()):  # one contiguous run per tile row
            k = bi - ai
            if k:
                xb[pos:pos + k] = ci.x[ai:bi]
                yb[pos:pos + k] = ci.y[ai:bi]
                sb[pos:pos + k] = ci.score[ai:bi]
                pos += k
        H, W = spec.rows, spec.cols
        img = np.zeros((H + 2) * (W + 2), np.uint8)
        if n:
            # (row_f, col_f) = (x, y) @ M + o, written out (BLAS is slow and erratic for skinny arrays), plus one
            # cell of padding on every side that collects the points outside the grid after clipping
            M, o = spec.world_to_rowcol_affine(x, y, yaw)
            for out, j, hi in ((rb, 0, H + 1.0), (cb, 1, W + 1.0)):
                np.multiply(xb, M[0, j], out=out)
                np.multiply(yb, M[1, j], out=tb)
                out += tb
                out += o[j] + 1.0
                np.clip(out, 0.0, hi, out=out)
            flat = rb.astype(np.int32)  # truncation == floor: all values are >= 0 here
            flat *= W + 2
            flat += cb.astype(np.int32)
            np.maximum.at(img, flat, sb)
        return img.reshape(H + 2, W + 2)[1:H + 1, 1:W + 1]

    def bev(self, x: float, y: float, yaw: float, spec: BevSpec | None = None,
            taxonomy: Taxonomy | None = None) -> np.ndarray:
        """(H, W) uint8 BEV channel image at pose (x, y, yaw): the same image as
        ``project_classes(*db.query(x, y, yaw, spec), spec, taxonomy)``, fast (the replay's per-step call)."""
        if self.geometry_only:
            raise KittiLangError(f"{self.path}: a geometry-only database (unlabelled_frames='geometry', no labels "
                                 "read) has no semantic BEV; use its occupancy BEV, or build the database from "
                                 "labelled frames")
        spec = spec or BevSpec()
        taxonomy = taxonomy or default_taxonomy()
        ci = self._semantic_columns(taxonomy, spec.height)
        return ci.back[self._scatter(ci, x, y, yaw, spec)]

    def occupancy(self, x: float, y: float, yaw: float, spec: BevSpec | None = None) -> np.ndarray:
        """(2, H, W) uint8 occupancy BEV [free, occupied] at pose (x, y, yaw) (Baseline 1; no semantics)."""
        spec = spec or BevSpec()
        return occupancy_from_scores(self._scatter(self._occupancy_columns(spec), x, y, yaw, spec))

    def bev_at_frame(self, frame: int, spec: BevSpec | None = None, taxonomy: Taxonomy | None = None,
                     dx: float = 0.0, dy: float = 0.0, dyaw: float = 0.0) -> np.ndarray:
        """BEV at a recorded frame's pose, optionally perturbed by (dx forward, dy left) metres in that frame's
        ego frame and ``dyaw`` radians."""
        x, y, yaw = perturb(self.frame_pose2d(frame), dx, dy, dyaw)
        return self.bev(x, y, yaw, spec, taxonomy)


def perturb(pose: tuple[float, float, float], dx: float = 0.0, dy: float = 0.0, dyaw: float = 0.0):
    """A planar pose moved by (dx forward, dy left) in its own ego frame and turned by ``dyaw`` (rad)."""
    x, y, yaw = pose
    c, s = np.cos(yaw), np.sin(yaw)
    return (float(x + c * dx - s * dy), float(y + s * dx + c * dy), float(yaw + dyaw))
