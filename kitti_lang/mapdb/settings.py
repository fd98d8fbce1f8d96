"""Settings of the map database. Everything here changes the database's contents, so all of it goes into
the cache key and into ``meta.json``; how a build runs (threads, chunk size) is not a setting."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from kitti_lang.data.labels import MOVING_CLASSES

DEFAULT_DROP_CLASSES: tuple[int, ...] = (1, *sorted(MOVING_CLASSES))  # outlier + moving-* (252-259)


class MapDBSettings(BaseModel):
    """How scans become the registered semantic point database.

    - ``min_range``/``max_range`` (m, in the scan's own frame): returns nearer than ``min_range`` hit the car
      or are noise; beyond ``max_range`` HDL-64E returns are sparse and pose errors grow with range. The BEV
      needs at most ~31 m (the default grid's far corner), and far points are seen again from nearer poses.
    - ``drop_classes``: SemanticKITTI ids removed before registration: moving objects (a registered map must
      not smear them along their tracks) and ``outlier`` (noise).
    - ``voxel_size`` (m): one point per occupied voxel, at the voxel centre, with the **majority** class of
      the points that fell in it over all scans (ties: the lower SemanticKITTI id, ``unlabeled`` last).
    - ``tile_bits``: tiles of ``2**tile_bits`` voxels on a side (default 16 x 0.2 m = 3.2 m): the spatial
      index, so a query reads only the tiles its window overlaps.
    - ``unlabelled_frames``: a frame without a label file is skipped (``skip``), registered with class 0
      (``include``), or an error (``error``). ``geometry`` builds a **geometry-only** database: every frame
      with a scan and a pose is registered and no label file is read (every point is class 0, unlabelled),
      so an unlabelled point never enters a semantic cell; it serves the occupancy BEV (Baseline 1, the
      realism report), and :meth:`MapDB.bev` refuses it. Without labels nothing can be dropped by class:
      moving objects stay in the map (smeared along their tracks) as they do for any occupancy map.
    - ``min_hits``: drop voxels observed by fewer points than this (1 keeps everything).
    - ``zref_resolution`` (m): cell size of the height reference raster (the LiDAR height of the nearest
      recorded pose), from which each point's terrain-following height ``zrel`` is computed.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    voxel_size: float = Field(0.2, gt=0.01, le=5.0)
    min_range: float = Field(2.0, ge=0.0)
    max_range: float = Field(40.0, gt=0.0, le=200.0)
    drop_classes: tuple[int, ...] = DEFAULT_DROP_CLASSES
    unlabelled_frames: Literal["skip", "include", "error", "geometry"] = "skip"
    tile_bits: int = Field(4, ge=1, le=8)
    min_hits: int = Field(1, ge=1)
    zref_resolution: float = Field(2.0, gt=0.0)

    @model_validator(mode="after")
    def _ranges(self):
        if self.min_range >= self.max_range:
            raise ValueError(f"min_range ({self.min_range}) must be below max_range ({self.max_range})")
        return self

    @property
    def geometry_only(self) -> bool:
        return self.unlabelled_frames == "geometry"

    @property
    def tile_size(self) -> float:
        return self.voxel_size * (1 << self.tile_bits)
