"""64-bit voxel keys: one int64 packs a voxel's integer position and its (compact) class, ordered so that
sorting keys sorts by tile (row-major), then column, then height, then class.

Bit layout, most significant first (``k = tile_bits``; 60 bits used, always non-negative)::

    ty (20-k) | tx (20-k) | ly (k) | lx (k) | iz (14) | class (6)

``ix = floor(x / voxel) + 2**19`` (likewise y), so x, y span +-2**19 voxels (+-105 km at 0.2 m);
``iz = floor(z / voxel) + 2**13`` (+-1.6 km). ``tx = ix >> k`` and ``lx = ix & (2**k - 1)``.

Classes are stored compactly (6 bits): SemanticKITTI ids in ascending order, ``unlabeled`` (0) last, so
that the majority vote breaks ties towards a labelled class. Ids the taxonomy does not know count as 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kitti_lang.data.labels import SEMANTIC_KITTI_CLASSES

XY_BITS = 20
Z_BITS = 14
CLASS_BITS = 6
XY_OFFSET = 1 << (XY_BITS - 1)
Z_OFFSET = 1 << (Z_BITS - 1)

COMPACT_CLASS_IDS = np.array(sorted(c for c in SEMANTIC_KITTI_CLASSES if c != 0) + [0], dtype=np.uint16)
assert len(COMPACT_CLASS_IDS) <= 1 << CLASS_BITS
UNLABELED_COMPACT = len(COMPACT_CLASS_IDS) - 1


def compact_class_lut() -> np.ndarray:
    """uint8 (65536,): SemanticKITTI id -> compact class (unknown ids -> the compact index of 0)."""
    lut = np.full(1 << 16, UNLABELED_COMPACT, np.uint8)
    lut[COMPACT_CLASS_IDS] = np.arange(len(COMPACT_CLASS_IDS), dtype=np.uint8)
    return lut


def known_class_mask() -> np.ndarray:
    m = np.zeros(1 << 16, bool)
    m[COMPACT_CLASS_IDS] = True
    return m


@dataclass(frozen=True)
class VoxelKeys:
    voxel_size: float
    tile_bits: int

    # shifts
    @property
    def s_z(self) -> int:
        return CLASS_BITS

    @property
    def s_lx(self) -> int:
        return CLASS_BITS + Z_BITS

    @property
    def s_ly(self) -> int:
        return self.s_lx + self.tile_bits

    @property
    def s_tx(self) -> int:
        return self.s_ly + self.tile_bits

    @property
    def s_ty(self) -> int:
        return self.s_tx + XY_BITS - self.tile_bits

    @property
    def tile_offset(self) -> int:
        """Tile index of world coordinate 0: ``tx = floor(x / tile_size) + tile_offset``."""
        return XY_OFFSET >> self.tile_bits

    @property
    def tile_size(self) -> float:
        return self.voxel_size * (1 << self.tile_bits)

    def tile_key(self, tx: np.ndarray, ty: np.ndarray) -> np.ndarray:
        """int64 tile key (row-major: ty, then tx) as stored in the database's tile index. ``tx`` may be one past
        the last tile of a row: the key is then the first of the next row (an exclusive upper bound)."""
        return (np.asarray(ty, np.int64) << (XY_BITS - self.tile_bits)) + np.asarray(tx, np.int64)

    def voxel_index(self, P: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(ix, iy, iz) int32 offset voxel indices of world points (N, 3), and a mask of those in range."""
        inv = np.float32(1.0 / self.voxel_size)
        return self.offset_index(*(np.floor(P[:, j] * inv) for j in range(3)))

    @staticmethod
    def offset_index(fx: np.ndarray, fy: np.ndarray, fz: np.ndarray):
        """Offset int32 indices and in-range mask from floored coordinates in voxel units (float arrays)."""
        lim = float(XY_OFFSET)
        ok = (fx >= -lim) & (fx < lim) & (fy >= -lim) & (fy < lim) & (fz >= -Z_OFFSET) & (fz < Z_OFFSET)
        out = []
        for a, off in ((fx, XY_OFFSET), (fy, XY_OFFSET), (fz, Z_OFFSET)):
            q = np.clip(a, -off, off - 1).astype(np.int32)  # clipped: out-of-range points are masked, not wrapped
            q += off
            out.append(q)
        return out[0], out[1], out[2], ok

    def pack(self, ix: np.ndarray, iy: np.ndarray, iz: np.ndarray, cls: np.ndarray) -> np.ndarray:
        """int64 keys of int32 offset indices and compact classes."""
        k = self.tile_bits
        m = np.int32((1 << k) - 1)
        tile = (iy >> k).astype(np.uint32)  # the tile key ty << (XY - k) | tx, in 32 bits when it fits
        if 2 * (XY_BITS - k) <= 32:
            tile <<= XY_BITS - k
            tile |= (ix >> k).astype(np.uint32)
            key = tile.astype(np.int64)
        else:
            key = tile.astype(np.int64)
            key <<= XY_BITS - k
            key |= ix >> k
        key <<= self.s_tx
        local = (iy & m) << k
        local |= ix & m
        low = local.astype(np.int64)
        low <<= self.s_lx
        key |= low
        zc = iz << CLASS_BITS
        zc |= cls
        key |= zc
        return key

    def unpack(self, key: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(ix, iy, iz, compact class) of keys (offset indices, as given to :meth:`pack`)."""
        key = np.asarray(key, np.int64)
        k = self.tile_bits
        m = (1 << k) - 1
        mt = (1 << (XY_BITS - k)) - 1
        ix = (((key >> self.s_tx) & mt) << k) | ((key >> self.s_lx) & m)
        iy = ((key >> self.s_ty) << k) | ((key >> self.s_ly) & m)
        iz = (key >> self.s_z) & ((1 << Z_BITS) - 1)
        return ix, iy, iz, (key & ((1 << CLASS_BITS) - 1)).astype(np.uint8)

    def centres(self, ix: np.ndarray, iy: np.ndarray, iz: np.ndarray) -> np.ndarray:
        """(N, 3) float32 world voxel centres of offset voxel indices."""
        vs = self.voxel_size
        out = np.empty((len(ix), 3), np.float32)
        for j, (a, off) in enumerate(((ix, XY_OFFSET), (iy, XY_OFFSET), (iz, Z_OFFSET))):
            out[:, j] = (a - off + 0.5) * vs
        return out
