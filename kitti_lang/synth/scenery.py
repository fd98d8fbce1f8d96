"""World geometry from a road graph: ground, class raster and labelled meshes, ready for the LiDAR.

A :class:`World` holds

- ``ground``: one heightfield mesh (1 m grid, only within ``ground_reach`` of a road) that follows a
  :class:`GroundModel` (smooth base height, e.g. the trajectory's elevation) plus small roughness and a
  kerb lift on sidewalks and verges. A flat plane would stall KISS-ICP; this one is not flat.
- ``raster``: SemanticKITTI class of the ground at 0.2 m (road 40, parking 44, sidewalk 48, lane marking
  60, terrain 72). The LiDAR labels ground hits by looking their (x, y) up here.
- ``objects``: one merged triangle mesh per class id (building 50, fence 51, vegetation 70, trunk 71,
  car 10, person 30, pole 80, traffic-light head 81, and with a KITTI-like profile moving-car 252 and
  moving-person 254), each triangle with an instance id (cars, persons).

Placement follows a road cross-section: carriageway, optional parking strips, kerb, sidewalk, an optional
paved forecourt, a setback verge (terrain, hedges, fences, trees), then lots of buildings with varied
widths, heights, setbacks and facade steps (segmented facades keep ICP from sliding along walls).
Nothing is placed within ``keep_out`` metres of the ego trajectory, so the replayed sensor never sits
inside an object. All randomness comes from ``numpy.random.default_rng`` seeded by the caller: same
seed, same world.

:func:`build_world` runs one function per layer, in this order (the order is part of the output: every
layer draws from one generator): raster (:func:`_draw_raster`), ground mesh (:func:`_ground_mesh`), per
road and side the street furniture (:func:`_street_lamps`, :func:`_kerb_trees`, :func:`_parked_cars`,
:func:`_pedestrians`, :func:`_lots`), the blocks' insides (:func:`_filler`), signals
(:func:`_traffic_lights`), traffic (:func:`_moving_traffic`, its own generator), then
:func:`_finalise`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import cv2
import numpy as np
import scipy.ndimage as ndi
from pydantic import BaseModel, ConfigDict, Field
from scipy.spatial import cKDTree

from kitti_lang.data.labels import class_name
from kitti_lang.truth.polyline import resample_polyline
from kitti_lang.truth.roadgraph import PARKING_WIDTH, RoadGraph

SENSOR_HEIGHT = 1.73  # HDL-64E mount height above the ground on the KITTI car (m)

ROAD, PARKING, SIDEWALK, LANE, TERRAIN = 40, 44, 48, 60, 72
BUILDING, FENCE, VEGETATION, TRUNK, CAR, PERSON, POLE, SIGN = 50, 51, 70, 71, 10, 30, 80, 81
MOVING_CAR, MOVING_PERSON = 252, 254  # SemanticKITTI's moving classes (the map database drops them)
_FORECOURT = 49  # raster code of forecourts while objects are placed (other-ground: buildings may stand on it)
_KERB_PARKING = 46  # raster code of unmarked parking lanes labelled other than road, while objects are placed
INSTANCE_CLASSES = (CAR, PERSON, MOVING_CAR, MOVING_PERSON)

# fields added after generator synth-1: left out of records and cache keys while at their default, so the
# clean profile's cache keys (and the worlds and networks built from them) stay valid
_LATER_FIELDS = frozenset({
    "seed_salt", "edge_line_share", "dash_period", "dash_length", "lamp_height", "parking_slot", "no_gap_share",
    "lot_gap", "park_items", "park_tree_share", "back_tree_share", "back_trees", "gap_tree_share",
    "filler_tree_share", "filler_bush_share", "filler_share", "mast_arm_share", "pedestrian_height",
    "forecourt", "forecourt_class", "moving_cars_per_100m", "moving_pedestrians_per_100m", "lot_building_share",
    "carriageway_parking_class", "street_tree_crown", "hedge_segment", "hedge_height", "garden_bushes_per_10m", "garden_bush_size",
    "mid_roughness", "ground_fit", "parked_car_shift",
})


def settings_record(model: BaseModel) -> dict:
    """``model_dump(mode="json")`` without the fields added after synth-1 that still hold their default."""
    d = model.model_dump(mode="json")
    later = getattr(type(model), "later_fields", frozenset())
    for k in later:
        if k in d and getattr(model, k) == type(model).model_fields[k].default:
            del d[k]
    return d


class ScenerySettings(BaseModel):
    """Scenery knobs (metres, shares in [0, 1]). The defaults are the ``clean`` profile (generator synth-1)."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    later_fields: ClassVar[frozenset] = _LATER_FIELDS

    raster_res: float = 0.2
    ground_res: float = 1.0
    ground_reach: float = 70.0
    road_roughness: float = 0.015
    verge_roughness: float = 0.05
    kerb_height: float = 0.12
    building_height: tuple[float, float] = (6.0, 17.0)
    building_depth: tuple[float, float] = (10.0, 18.0)
    lot_width: tuple[float, float] = (9.0, 26.0)
    setback: tuple[float, float] = (1.0, 7.0)
    park_lot_share: float = 0.22
    tree_lined_share: float = 0.85
    yard_tree_share: float = 0.5
    tree_spacing: tuple[float, float] = (6.0, 11.0)
    lamp_spacing: tuple[float, float] = (22.0, 38.0)
    parking_occupancy: float = 0.65
    pedestrians_per_100m: float = 1.5
    hedge_share: float = 0.6
    bush_share: float = 0.32
    back_row_share: float = 0.25
    parking_bay_share: float = 0.3
    filler_spacing: float = 9.0
    filler_clearance: float = 12.0
    fence_share: float = 0.3
    keep_out: float = 2.4
    marking_share: float = 0.75
    # --- named since synth-2 (issue 18); the values are synth-1's inline constants
    seed_salt: int = Field(9001, description="second word of the scenery generator's seed, after the world seed")
    edge_line_share: float = Field(0.4, description="share of marked roads that also get edge lines")
    dash_period: float = Field(9.0, description="centre-line dash period (m)")
    dash_length: float = Field(3.0, description="centre-line dash length (m)")
    lamp_height: tuple[float, float] = (6.5, 9.0)
    parking_slot: tuple[float, float] = Field((5.4, 7.5), description="kerbside parking slot length (m)")
    no_gap_share: float = Field(0.45, description="share of lots that touch the next lot (no gap between them)")
    lot_gap: tuple[float, float] = Field((1.0, 8.0), description="gap between lots otherwise (m): driveways, yards")
    park_items: tuple[int, int] = Field((4, 11), description="trees and bushes per park lot (high exclusive)")
    park_tree_share: float = 0.6
    back_tree_share: float = Field(0.8, description="lots without a back row that get trees behind the building")
    back_trees: tuple[int, int] = (2, 5)
    gap_tree_share: float = Field(0.75, description="gaps between lots with trees in them")
    filler_share: float = Field(1.0, description="share of filler candidates (blocks' insides) kept")
    filler_tree_share: float = 0.65
    filler_bush_share: float = 0.25
    mast_arm_share: float = Field(0.4, description="signals on two-lane roads with a mast arm over the lanes")
    pedestrian_height: tuple[float, float] = (1.55, 1.9)
    street_tree_crown: tuple[float, float] = Field((1.8, 3.4), description="crown radius of kerbside trees (m)")
    hedge_segment: float = Field(0.0, description="hedges in pieces of at most this length (m) along the sidewalk "
                                                 "(0: one straight box per lot)")
    hedge_height: tuple[float, float] = (1.0, 2.6)
    garden_bushes_per_10m: float = Field(0.0, description="bushes in the front gardens between sidewalk and facade "
                                                          "(per 10 m of frontage; their own generator)")
    garden_bush_size: tuple[float, float] = Field((0.6, 1.5), description="garden bush radius range (m)")
    mid_roughness: float = Field(0.03, ge=0, description="std (m) of the ground's mid-scale undulation (4 m correlation)")
    ground_fit: bool = Field(False, description="twins: one smooth ground fitted to the trajectory's heights (passes over "
                                                "the same place agree, bounded vertical curvature, tilted only sideways "
                                                "with the car); False: tilted like the car, blended between poses")
    lot_building_share: float = Field(1.0, description="non-park lots that get a building (else a yard: verge only)")
    # --- KITTI-like profile only (off in clean)
    forecourt: float = Field(0.0, description="paved band beyond the sidewalk (m), labelled forecourt_class")
    forecourt_class: int = SIDEWALK
    carriageway_parking_class: int = Field(ROAD, description="label of unmarked kerbside parking lanes")
    moving_cars_per_100m: float = Field(0.0, description="moving cars on the far lane (labelled moving-car 252)")
    moving_pedestrians_per_100m: float = Field(0.0, description="walking people on sidewalks (moving-person 254)")
    parked_car_shift: tuple[float, float] | None = Field(
        None, description="parked cars: per-car lateral shift (m, + = towards the kerb) from the middle of the parking "
                          "lane, drawn uniformly from this range with its own generator (None: every car in the middle)")


# ---------------------------------------------------------------------------------------------------------
# ground height


def fit_path_heights(P: np.ndarray, sigma_gps: float = 0.5, sigma_meet: float = 0.03, sigma_bend: float = 0.01,
                     meet_radius: float = 3.0, min_gap: int = 10) -> np.ndarray:
    """Heights for path samples ``P`` (n, 3; about 2 m apart, in drive order) that follow the recorded z
    (std ``sigma_gps``), agree where two passes meet (each sample and the nearest one within ``meet_radius`` m that is
    more than ``min_gap`` samples away along the path: std ``sigma_meet``) and bend smoothly (second difference std
    ``sigma_bend`` m: a 0.5 % change of slope per 2 m), by sparse least squares."""
    import scipy.sparse as sp
    from scipy.sparse.linalg import spsolve

    n = len(P)
    if n < 3:
        return P[:, 2].copy()
    rows, cols, vals, rhs = [], [], [], []

    def eq(idx, coef, b, w):
        r = len(rhs)
        rows.extend([r] * len(idx))
        cols.extend(idx)
        vals.extend(c * w for c in coef)
        rhs.append(b * w)

    for i in range(n):
        eq([i], [1.0], P[i, 2], 1.0 / sigma_gps)
    for i in range(1, n - 1):
        eq([i - 1, i, i + 1], [1.0, -2.0, 1.0], 0.0, 1.0 / sigma_bend)
    # each sample meets the nearest sample of another pass (not every one within reach: on a slope, samples
    # a few metres apart along the street do not share a height)
    dist, nb = cKDTree(P[:, :2]).query(P[:, :2], k=min(12, n), distance_upper_bound=meet_radius)
    other = np.isfinite(dist) & (np.abs(nb - np.arange(n)[:, None]) > min_gap)
    pairs = set()
    for i in np.nonzero(other.any(1))[0].tolist():
        j = int(nb[i, np.argmax(other[i])])
        pairs.add((min(i, j), max(i, j)))
    for i, j in sorted(pairs):
        eq([i, j], [1.0, -1.0], 0.0, 1.0 / sigma_meet)
    A = sp.csr_matrix((vals, (rows, cols)), shape=(len(rhs), n))
    return np.asarray(spsolve((A.T @ A).tocsc(), A.T @ np.asarray(rhs)), np.float64)


@dataclass
class GroundModel:
    """Smooth ground height z(x, y) on a regular grid (bilinear), in the world frame."""

    x0: float
    y0: float
    res: float
    Z: np.ndarray  # (ny, nx)

    def height(self, xy: np.ndarray) -> np.ndarray:
        xy = np.atleast_2d(xy)
        fx = np.clip((xy[:, 0] - self.x0) / self.res, 0, self.Z.shape[1] - 1.000001)
        fy = np.clip((xy[:, 1] - self.y0) / self.res, 0, self.Z.shape[0] - 1.000001)
        ix, iy = fx.astype(np.int64), fy.astype(np.int64)
        tx, ty = fx - ix, fy - iy
        Z = self.Z
        return ((Z[iy, ix] * (1 - tx) + Z[iy, ix + 1] * tx) * (1 - ty) + (Z[iy + 1, ix] * (1 - tx) + Z[iy + 1, ix + 1] * tx) * ty)

    def height_at(self, xy) -> np.float64:
        """``height(xy)[0]`` of one float64 point, bit for bit: the same IEEE double operations in the same order
        on Python floats (no arrays: ~30x faster for the one-point lookups of the scenery layers)."""
        a = np.asarray(xy)
        if a.dtype != np.float64 or a.shape != (2,):
            return self.height(np.atleast_2d(a))[0]
        Z = self.Z
        fx = min(max((float(a[0]) - self.x0) / self.res, 0.0), Z.shape[1] - 1.000001)
        fy = min(max((float(a[1]) - self.y0) / self.res, 0.0), Z.shape[0] - 1.000001)
        ix, iy = int(fx), int(fy)
        tx, ty = fx - ix, fy - iy
        z00, z01, z10, z11 = float(Z[iy, ix]), float(Z[iy, ix + 1]), float(Z[iy + 1, ix]), float(Z[iy + 1, ix + 1])
        return np.float64((z00 * (1 - tx) + z01 * tx) * (1 - ty) + (z10 * (1 - tx) + z11 * tx) * ty)

    @classmethod
    def from_poses(cls, velo2world: np.ndarray, bounds, res: float = 4.0, sensor_height: float = SENSOR_HEIGHT,
                   lateral_cap: float = 25.0, fit: bool = False) -> "GroundModel":
        """Ground that passes ``sensor_height`` below every pose, tilted like the car, blended between poses
        (inverse-distance weights over the 8 nearest samples of the path).

        ``fit``: the heights under the path are :func:`fit_path_heights` (passes over the same place agree, the
        path bends vertically no more than a street does) and the ground is tilted only sideways with the car.
        KITTI's ground-truth heights disagree between passes over one street and its pitch disagrees with the
        slope of its own trajectory by ~1 % (00, 05, 07), so planes tilted like the car and blended at the
        poses' heights undulate and step under the sensor (twin 00, frames 0-100 every 5th: sensor height std
        7.7 cm, slope std 1.5 %; real scans 2.4 cm, 0.6 %)."""
        P = velo2world[:, :3, 3]
        d = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(P[:, :2], axis=0), axis=1))]
        pick = np.unique(np.searchsorted(d, np.arange(0.0, d[-1] + 1e-9, 2.0)).clip(0, len(P) - 1))
        up = velo2world[pick, :3, 2]
        g = P[pick] - sensor_height * up
        if fit:
            fwd = velo2world[pick, :3, 0].copy()
            fwd[:, 2] = 0.0
            fwd /= np.maximum(np.linalg.norm(fwd, axis=1, keepdims=True), 1e-9)
            up = up - (up * fwd).sum(1, keepdims=True) * fwd  # keep the roll, drop the pitch
            up /= np.linalg.norm(up, axis=1, keepdims=True)
            g = np.c_[P[pick, :2], fit_path_heights(P[pick])] - sensor_height * up
        x0, y0, x1, y1 = bounds
        nx, ny = int(math.ceil((x1 - x0) / res)) + 2, int(math.ceil((y1 - y0) / res)) + 2
        gx, gy = np.meshgrid(x0 + res * np.arange(nx), y0 + res * np.arange(ny))
        q = np.stack([gx.ravel(), gy.ravel()], 1)
        k = min(8, len(g))
        dist, idx = cKDTree(g[:, :2]).query(q, k=k, workers=-1)
        dist, idx = dist.reshape(len(q), k), idx.reshape(len(q), k)
        off = q[:, None, :] - g[idx, :2]
        n = np.linalg.norm(off, axis=2, keepdims=True)
        off = off * np.minimum(1.0, lateral_cap / np.maximum(n, 1e-9))
        nz = np.maximum(up[idx, 2], 0.5)
        zi = g[idx, 2] - (up[idx, 0] * off[..., 0] + up[idx, 1] * off[..., 1]) / nz
        w = 1.0 / (dist**2 + 1.0)
        Z = (w * zi).sum(1) / w.sum(1)
        return cls(x0, y0, res, Z.reshape(ny, nx))

    @classmethod
    def hills(cls, bounds, rng: np.random.Generator, amplitude: float = 1.5, res: float = 4.0,
              flat_radius: float = 25.0, base: float = -SENSOR_HEIGHT) -> "GroundModel":
        """Gentle random hills (a few cosines, wavelengths 80-300 m), flat and at ``base`` near the origin."""
        x0, y0, x1, y1 = bounds
        nx, ny = int(math.ceil((x1 - x0) / res)) + 2, int(math.ceil((y1 - y0) / res)) + 2
        gx, gy = np.meshgrid(x0 + res * np.arange(nx), y0 + res * np.arange(ny))
        Z = np.zeros_like(gx)
        for _ in range(5):
            lam = rng.uniform(80, 300)
            th = rng.uniform(0, 2 * np.pi)
            ph = rng.uniform(0, 2 * np.pi)
            Z += np.cos(2 * np.pi * (gx * np.cos(th) + gy * np.sin(th)) / lam + ph) * rng.uniform(0.3, 1.0)
        Z *= amplitude / max(np.abs(Z).max(), 1e-9)
        r = np.clip((np.hypot(gx, gy) - flat_radius) / (3 * flat_radius), 0, 1)
        w = r**2 * (3 - 2 * r)  # exactly flat within flat_radius, smooth beyond
        return cls(x0, y0, res, base + w * Z)


# ---------------------------------------------------------------------------------------------------------
# meshes


@dataclass
class Mesh:
    V: np.ndarray  # (n, 3) float32
    F: np.ndarray  # (m, 3) uint32
    inst: np.ndarray | None = None  # (m,) uint16 per triangle


_BOX_V = np.array([[-.5, -.5, 0], [.5, -.5, 0], [.5, .5, 0], [-.5, .5, 0], [-.5, -.5, 1], [.5, -.5, 1], [.5, .5, 1], [-.5, .5, 1]])
_BOX_F = np.array([[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5],
                   [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]])


def _prism_template(n: int = 8):
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    ring = np.stack([np.cos(a), np.sin(a)], 1)
    V = np.vstack([np.c_[ring, np.zeros(n)], np.c_[ring, np.ones(n)], [[0, 0, 0], [0, 0, 1]]])
    F = []
    for i in range(n):
        j = (i + 1) % n
        F += [[i, j, n + j], [i, n + j, n + i], [2 * n, j, i], [2 * n + 1, n + i, n + j]]
    return V, np.array(F)


def _icosphere(subdiv: int = 1):
    t = (1 + 5**0.5) / 2
    V = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
         [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]]
    F = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6],
         [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]]
    V = [np.array(v, float) / np.linalg.norm(v) for v in V]
    for _ in range(subdiv):
        cache, F2 = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = (V[a] + V[b]) / 2
                V.append(m / np.linalg.norm(m))
                cache[key] = len(V) - 1
            return cache[key]

        for a, b, c in F:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            F2 += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
        F = F2
    return np.array(V), np.array(F)


_PRISM_V, _PRISM_F = _prism_template(8)
_ICO_V, _ICO_F = _icosphere(1)


def _instance_mesh(templ_V, templ_F, scale: np.ndarray, rot_yaw: np.ndarray, offset: np.ndarray, inst: np.ndarray,
                   jitter: np.ndarray | None = None) -> Mesh:
    """K copies of a template: scaled (K, 3), rotated about z, translated (K, 3)."""
    K = len(offset)
    if K == 0:
        return Mesh(np.zeros((0, 3), np.float32), np.zeros((0, 3), np.uint32), np.zeros(0, np.uint16))
    V = templ_V[None, :, :] * scale[:, None, :]
    if jitter is not None:
        V = V * jitter
    c, s = np.cos(rot_yaw)[:, None], np.sin(rot_yaw)[:, None]
    x = V[..., 0] * c - V[..., 1] * s
    y = V[..., 0] * s + V[..., 1] * c
    V = np.stack([x, y, V[..., 2]], -1) + offset[:, None, :]
    nv = templ_V.shape[0]
    F = templ_F[None, :, :] + (np.arange(K) * nv)[:, None, None]
    return Mesh(V.reshape(-1, 3).astype(np.float32), F.reshape(-1, 3).astype(np.uint32),
                np.repeat(inst.astype(np.uint16), len(templ_F)))


class _Collector:
    """Accumulates primitives per class as arrays; meshes are made in one vectorised step per kind."""

    def __init__(self):
        self.items: dict[str, list] = {"box": [], "prism": [], "ellipsoid": []}

    # ``low``: the object reaches below head height (2.6 m above ground), so it must keep clear of the ego path
    def box(self, cls, x, y, z, length, width, height, yaw, inst=0, low=True):
        self.items["box"].append((cls, x, y, z, length, width, height, yaw, inst, low))

    def prism(self, cls, x, y, z, radius, height, inst=0, low=True):
        self.items["prism"].append((cls, x, y, z, radius, radius, height, 0.0, inst, low))

    def ellipsoid(self, cls, x, y, z, rx, ry, rz, inst=0, low=True):
        self.items["ellipsoid"].append((cls, x, y, z, rx, ry, rz, 0.0, inst, low))

    def arrays(self, kind) -> np.ndarray:
        a = self.items[kind]
        return np.array(a, dtype=np.float64).reshape(-1, 10)


# ---------------------------------------------------------------------------------------------------------
# world


@dataclass
class World:
    ground: Mesh
    objects: dict[int, Mesh]
    raster: np.ndarray  # (H, W) uint8 SemanticKITTI class of the ground
    raster_origin: tuple[float, float]
    raster_res: float
    ground_model: GroundModel
    stats: dict = field(default_factory=dict)

    def ground_class(self, xy: np.ndarray) -> np.ndarray:
        ix = ((xy[:, 0] - self.raster_origin[0]) / self.raster_res).astype(np.int64)
        iy = ((xy[:, 1] - self.raster_origin[1]) / self.raster_res).astype(np.int64)
        H, W = self.raster.shape
        ok = (ix >= 0) & (iy >= 0) & (ix < W) & (iy < H)
        out = np.full(len(xy), TERRAIN, np.uint8)
        out[ok] = self.raster[iy[ok], ix[ok]]
        return out

    def triangle_count(self) -> int:
        return len(self.ground.F) + sum(len(m.F) for m in self.objects.values())


def junction_disc_radius(graph: RoadGraph, node: int) -> float:
    """Radius of the paved disc drawn at a node (rounded junction corners), as ``road_mask`` uses it."""
    return graph.junction_radius(node)


def _side_frames(P: np.ndarray):
    t = np.gradient(P, axis=0)
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-12)
    n = np.stack([-t[:, 1], t[:, 0]], 1)
    return t, n, np.arctan2(t[:, 1], t[:, 0])


def _px(P, origin, res):
    """World xy -> cv2 fixed-point pixel coordinates (``_SHIFT`` sub-pixel bits)."""
    return np.round(((P - origin) / res) * (1 << _SHIFT)).astype(np.int32).reshape(-1, 1, 2)


_SHIFT = 4  # cv2 sub-pixel bits


def _draw_bands(img, graph: RoadGraph, roads, dense, st: ScenerySettings, rng, origin):
    """Forecourts (KITTI-like profile), sidewalks and parking strips, per side, as bands between offset curves."""
    res = st.raster_res

    def band(P, n, sgn, d1, d2, c):
        poly = np.vstack([P + sgn * d1 * n, (P + sgn * d2 * n)[::-1]])
        cv2.fillPoly(img, [_px(poly, origin, res)], int(c), lineType=cv2.LINE_8, shift=_SHIFT)

    if st.forecourt > 0:  # draws nothing from rng: the clean profile's stream is unchanged
        for r in roads:
            P = dense[r.id]
            _, n, _ = _side_frames(P)
            for side, sgn in ((0, 1.0), (1, -1.0)):
                walk = r.width / 2 + PARKING_WIDTH * r.parking[side] + r.sidewalk
                band(P, n, sgn, walk - 0.1, walk + st.forecourt, _FORECOURT)
    for cls_pass in ("sidewalk", "parking"):
        for r in roads:
            P = dense[r.id]
            _, n, _ = _side_frames(P)
            for side, sgn in ((0, 1.0), (1, -1.0)):
                kerb = r.width / 2 + PARKING_WIDTH * r.parking[side]
                if cls_pass == "sidewalk":
                    band(P, n, sgn, kerb, kerb + r.sidewalk, SIDEWALK)
                elif r.parking[side]:
                    # SemanticKITTI labels most kerbside parking lanes road; marked bays are parking
                    c = PARKING if rng.random() < st.parking_bay_share else st.carriageway_parking_class
                    if c not in (PARKING, ROAD):
                        c = _KERB_PARKING  # cars stand on it, nothing else does; relabelled after placement
                    band(P, n, sgn, r.width / 2 - 0.2, kerb, c)
        if cls_pass == "sidewalk":  # fill the outer corner where a road bends at a node
            for nd in graph.nodes.values():
                if graph.degree(nd.id) == 2:
                    rr = max(graph.roads[k].width / 2 + max(graph.roads[k].parking) * PARKING_WIDTH + graph.roads[k].sidewalk
                             for k in graph._incident[nd.id])
                    cv2.circle(img, tuple(_px(nd.xy, origin, res).ravel()), int(rr / res * (1 << _SHIFT)), SIDEWALK, -1,
                               cv2.LINE_8, _SHIFT)


def _draw_carriageways(img, graph: RoadGraph, roads, dense, keep_xy, st: ScenerySettings, origin):
    """Road surface: each road's width along its centreline, junction discs, and the ego path (2 m wide)."""
    res = st.raster_res
    for r in roads:
        cv2.polylines(img, [_px(dense[r.id], origin, res)], False, ROAD, max(1, int(round(r.width / res))), cv2.LINE_8, _SHIFT)
    for nd in graph.nodes.values():
        if graph.degree(nd.id) >= 2:
            cv2.circle(img, tuple(_px(nd.xy, origin, res).ravel()), int(junction_disc_radius(graph, nd.id) / res * (1 << _SHIFT)),
                       ROAD, -1, cv2.LINE_8, _SHIFT)
    if keep_xy is not None and len(keep_xy) > 1:
        cv2.polylines(img, [_px(keep_xy, origin, res)], False, ROAD, max(1, int(round(2.0 / res))), cv2.LINE_8, _SHIFT)


def _draw_markings(img, graph: RoadGraph, roads, dense, st: ScenerySettings, rng, origin):
    """Lane markings on road cells: dashed centre line, optional edge lines, stop lines and zebras at signals."""
    res = st.raster_res
    marks = np.zeros(img.shape, np.uint8)
    for r in roads:
        P = dense[r.id]
        if len(P) < 3 or rng.random() > st.marking_share:
            continue
        _, n, _ = _side_frames(P)
        s = np.arange(len(P), dtype=float)
        cu = junction_disc_radius(graph, r.u) + 2.0 if graph.degree(r.u) >= 2 else 1.0
        cv_ = junction_disc_radius(graph, r.v) + 2.0 if graph.degree(r.v) >= 2 else 1.0
        inside = (s > cu) & (s < s[-1] - cv_)
        dash = inside & ((s % st.dash_period) < st.dash_length)
        runs = np.flatnonzero(np.diff(np.r_[0, dash.astype(np.int8), 0]))
        lines = [P[a:b] for a, b in zip(runs[::2], runs[1::2]) if b - a >= 2]
        if rng.random() < st.edge_line_share:
            for sgn in (1.0, -1.0):
                E = P + sgn * (r.width / 2 - 0.3) * n
                runs2 = np.flatnonzero(np.diff(np.r_[0, inside.astype(np.int8), 0]))
                lines += [E[a:b] for a, b in zip(runs2[::2], runs2[1::2]) if b - a >= 2]
        if lines:
            cv2.polylines(marks, [_px(L, origin, res) for L in lines], False, 1, 1, cv2.LINE_8, _SHIFT)
    for nd in graph.nodes.values():
        if not nd.traffic_light:
            continue
        for b in graph.branches(nd.id):
            r = graph.roads[b.road]
            P = resample_polyline(r.oriented(nd.id), 0.5)
            if len(P) < 40:
                continue
            k0 = int((junction_disc_radius(graph, nd.id) + 1.0) / 0.5)
            t = P[k0 + 1] - P[k0]
            t /= np.linalg.norm(t)
            n = np.array([-t[1], t[0]])
            hw = r.width / 2
            # stop line across the lanes arriving at the node (they are on the left of the outgoing direction)
            cv2.polylines(marks, [_px(np.vstack([P[k0], P[k0] + n * hw]), origin, res)], False, 1, 2, cv2.LINE_8, _SHIFT)
            # zebra just outside the stop line
            for q in np.arange(-hw + 0.4, hw - 0.2, 1.0):
                c0 = P[k0] + t * 1.5 + n * q
                cv2.polylines(marks, [_px(np.vstack([c0, c0 + t * 3.0]), origin, res)], False, 1, 2, cv2.LINE_8, _SHIFT)
    img[(marks > 0) & (img == ROAD)] = LANE


def _draw_raster(graph: RoadGraph, keep_xy: np.ndarray | None, st: ScenerySettings, rng, origin, shape):
    """The ground class raster: terrain, then bands, carriageways and markings on top."""
    img = np.full(shape, TERRAIN, np.uint8)
    roads = sorted(graph.roads.values(), key=lambda r: r.id)
    dense = {r.id: resample_polyline(r.centreline, 1.0) for r in roads}
    _draw_bands(img, graph, roads, dense, st, rng, origin)
    _draw_carriageways(img, graph, roads, dense, keep_xy, st, origin)
    _draw_markings(img, graph, roads, dense, st, rng, origin)
    return img


@dataclass
class _Frame:
    """The raster's and ground grid's placement: origin (bx0, by0), far corner, raster shape."""

    bx0: float
    by0: float
    bx1: float
    by1: float
    H: int
    W: int

    @property
    def origin(self) -> np.ndarray:
        return np.array([self.bx0, self.by0])


def _world_frame(graph: RoadGraph, keep_xy, st: ScenerySettings) -> _Frame:
    res, gres = st.raster_res, st.ground_res
    bx0, by0, bx1, by1 = graph.bounds(margin=st.ground_reach)
    if keep_xy is not None and len(keep_xy):
        bx0, by0 = min(bx0, keep_xy[:, 0].min() - 20), min(by0, keep_xy[:, 1].min() - 20)
        bx1, by1 = max(bx1, keep_xy[:, 0].max() + 20), max(by1, keep_xy[:, 1].max() + 20)
    bx0, by0 = math.floor(bx0 / gres) * gres, math.floor(by0 / gres) * gres
    return _Frame(bx0, by0, bx1, by1, int(math.ceil((by1 - by0) / res)) + 1, int(math.ceil((bx1 - bx0) / res)) + 1)


def _ground_mesh(raster, ground: GroundModel, fr: _Frame, st: ScenerySettings, rng) -> tuple[Mesh, np.ndarray]:
    """The ground heightfield on the ``ground_res`` grid within ``ground_reach`` of paved ground (base height,
    fine and mid-scale roughness, kerb lift); also the distance (m) of every grid vertex to paved ground."""
    gres = st.ground_res
    f = int(round(gres / st.raster_res))
    nxv, nyv = (fr.W - 1) // f + 1, (fr.H - 1) // f + 1
    coarse = raster[: (nyv - 1) * f + 1: f, : (nxv - 1) * f + 1: f]
    paved = (coarse != TERRAIN).astype(np.uint8)
    dist = cv2.distanceTransform(1 - paved, cv2.DIST_L2, 5) * gres
    near = dist <= st.ground_reach
    gx, gy = np.meshgrid(fr.bx0 + gres * np.arange(nxv), fr.by0 + gres * np.arange(nyv))
    base = ground.height(np.stack([gx.ravel(), gy.ravel()], 1)).reshape(gx.shape)
    fine = ndi.gaussian_filter(rng.standard_normal(gx.shape), 0.8)
    fine /= max(fine.std(), 1e-9)
    mid = ndi.gaussian_filter(rng.standard_normal(gx.shape), 4.0)
    mid /= max(mid.std(), 1e-9)
    road_like = np.isin(coarse, (ROAD, LANE, PARKING, _KERB_PARKING))
    rough = np.where(road_like, st.road_roughness, st.verge_roughness) * fine + st.mid_roughness * mid
    lift = np.where(np.isin(coarse, (SIDEWALK, _FORECOURT)), st.kerb_height,
                    np.where(coarse == TERRAIN, st.kerb_height + 0.03, 0.0))
    Zg = base + rough + lift
    cell = near[:-1, :-1] | near[1:, :-1] | near[:-1, 1:] | near[1:, 1:]
    iy, ix = np.nonzero(cell)
    a, b, c, d = iy * nxv + ix, iy * nxv + ix + 1, (iy + 1) * nxv + ix + 1, (iy + 1) * nxv + ix
    F = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)]).astype(np.int64)
    used, inv = np.unique(F, return_inverse=True)
    Vall = np.stack([gx.ravel(), gy.ravel(), Zg.ravel()], 1)
    return Mesh(Vall[used].astype(np.float32), inv.reshape(-1, 3).astype(np.uint32)), dist


class _Placer:
    """What the object layers share: the collector, the generator, settings, ground height, instance ids."""

    def __init__(self, col: _Collector, rng, st: ScenerySettings, ground: GroundModel):
        self.col, self.rng, self.st, self.ground = col, rng, st, ground
        self._inst: dict[int, int] = {}

    def z(self, xy) -> float:
        return self.ground.height_at(xy)

    def next_inst(self, c: int) -> int:
        self._inst[c] = self._inst.get(c, 0) + 1
        return self._inst[c]


@dataclass
class _Street:
    """One road resampled every metre, with its frames and the stretch clear of junction discs."""

    road: object
    P: np.ndarray
    t: np.ndarray
    n: np.ndarray
    yaw: np.ndarray
    cu: float  # start of the clear stretch (m from u)
    cv: float  # clearance at the v end (m)

    @property
    def L(self) -> int:
        return len(self.P) - 1

    def at(self, sv: float, off: float, sgn: float):
        i = min(max(round(sv), 0), self.L)
        return self.P[i] + sgn * off * self.n[i], self.yaw[i]


def _street(graph: RoadGraph, r) -> _Street | None:
    P = resample_polyline(r.centreline, 1.0)
    if len(P) < 4:
        return None
    t, n, yaw = _side_frames(P)
    cu = (junction_disc_radius(graph, r.u) + 3.0) if graph.degree(r.u) >= 2 else 0.0
    cv_ = (junction_disc_radius(graph, r.v) + 3.0) if graph.degree(r.v) >= 2 else 0.0
    return _Street(r, P, t, n, yaw, cu, cv_)


def _street_lamps(pl: _Placer, s: _Street, sgn: float, kerb: float) -> None:
    rng, st = pl.rng, pl.st
    sv = rng.uniform(0, st.lamp_spacing[1]) + s.cu
    while sv < s.L - s.cv:
        p, yw = s.at(sv, kerb + 0.5, sgn)
        h = rng.uniform(*st.lamp_height)
        pl.col.prism(POLE, p[0], p[1], pl.z(p) - 0.3, 0.11, h + 0.3)
        arm = p - sgn * s.n[int(round(sv))] * 0.9
        pl.col.box(POLE, arm[0], arm[1], pl.z(p) + h - 0.15, 0.25, 1.8, 0.15, yw, low=False)
        sv += rng.uniform(*st.lamp_spacing)


def _kerb_trees(pl: _Placer, s: _Street, sgn: float, kerb: float) -> None:
    """Street trees on the sidewalk by the kerb, one crown each, carried above 2.8 m (a car passes under)."""
    sv = pl.rng.uniform(2, pl.st.tree_spacing[1]) + s.cu
    while sv < s.L - s.cv:
        p, _ = s.at(sv, kerb + 0.9, sgn)
        _tree(pl.col, pl.rng, p, pl.z(p), crown=pl.st.street_tree_crown)
        sv += pl.rng.uniform(*pl.st.tree_spacing)


def _parked_cars(pl: _Placer, s: _Street, sgn: float) -> None:
    rng, st, r = pl.rng, pl.st, s.road
    sv = s.cu + rng.uniform(0, 3)
    while sv < s.L - s.cv - 3:
        slot = rng.uniform(*st.parking_slot)
        if rng.random() < st.parking_occupancy:
            off = r.width / 2 + PARKING_WIDTH / 2
            if st.parked_car_shift is not None:  # its own generator: the scenery's draws stay those of no shift
                off += float(np.random.default_rng([st.seed_salt, 77, r.id, int(sv * 100)]).uniform(*st.parked_car_shift))
            p, yw = s.at(sv + slot / 2, off, sgn)
            _car(pl.col, rng, p, pl.z(p), yw + (np.pi if rng.random() < 0.5 else 0.0) + rng.normal(0, 0.03), pl.next_inst(CAR))
        sv += slot


def _pedestrians(pl: _Placer, s: _Street, sgn: float, kerb: float, cls: int = PERSON, per_100m: float | None = None) -> None:
    rng, st, r = pl.rng, pl.st, s.road
    rate = st.pedestrians_per_100m if per_100m is None else per_100m
    npd = rng.poisson(rate * max(s.L - s.cu - s.cv, 0) / 100)
    for sv in np.sort(rng.uniform(s.cu, max(s.cu, s.L - s.cv), npd)):
        p, _ = s.at(sv, kerb + rng.uniform(0.5, max(0.6, r.sidewalk - 0.4)), sgn)
        h = rng.uniform(*st.pedestrian_height)
        z = pl.z(p)
        i_ = pl.next_inst(cls)
        pl.col.prism(cls, p[0], p[1], z - 0.1, 0.2, h * 0.82 + 0.1, i_)
        pl.col.ellipsoid(cls, p[0], p[1], z + h * 0.9, 0.11, 0.11, 0.12, i_)


def _park_lot(pl: _Placer, q0, t, n_out, front, wl, depth) -> None:
    rng = pl.rng
    for _ in range(rng.integers(*pl.st.park_items)):
        q = q0 + n_out * (front + rng.uniform(0, depth + 8)) + t * rng.uniform(-wl / 2, wl / 2)
        if rng.random() < pl.st.park_tree_share:
            _tree(pl.col, rng, q, pl.z(q), big=True, low_crown=True)
        else:
            _bush(pl.col, rng, q, pl.z(q), 1.8)


def _built_lot(pl: _Placer, q0, t, n_out, yaw, front, walk, wl, depth, road_height) -> None:
    """A building on the lot, then a second row behind it or trees in its back yard."""
    rng, st = pl.rng, pl.st
    h = float(np.clip(road_height * rng.uniform(0.7, 1.3), *st.building_height))
    _building(pl.col, rng, q0, t, n_out, yaw, front, walk, wl, depth, h, pl.z(q0))
    back = front + depth + rng.uniform(4.0, 12.0)
    if rng.random() < st.back_row_share:  # a second row behind (courtyards, the next street)
        _building(pl.col, rng, q0, t, n_out, yaw, back, back, wl * rng.uniform(0.7, 1.1),
                  rng.uniform(8.0, 16.0), float(np.clip(h * rng.uniform(0.8, 1.4), *st.building_height)), pl.z(q0))
    elif rng.random() < st.back_tree_share:
        for _ in range(rng.integers(*st.back_trees)):
            q = q0 + n_out * (back + rng.uniform(0, 6)) + t * rng.uniform(-wl / 2, wl / 2)
            _tree(pl.col, rng, q, pl.z(q), big=True, low_crown=True)


def _verge(pl: _Placer, s: _Street, sgn: float, i: int, walk, setback, wl, gap) -> None:
    """In front of the lot: a front-yard tree, then a hedge along the sidewalk, bushes, or grass."""
    rng, st = pl.rng, pl.st
    q0, t, n_out, yaw = s.P[i], s.t[i], sgn * s.n[i], s.yaw[i]
    if setback > 3.0 and rng.random() < st.yard_tree_share:
        q = q0 + n_out * (walk + setback / 2) + t * rng.uniform(-wl / 3, wl / 3)
        _tree(pl.col, rng, q, pl.z(q), big=True, low_crown=True)
    u_ = rng.random()
    if setback > 0.7 and u_ < st.hedge_share:
        hd = min(setback - 0.2, rng.uniform(0.6, 1.4))
        q = q0 + n_out * (walk + hd / 2 + 0.15)  # hedges line the sidewalk
        length, height = (wl + gap) * rng.uniform(0.7, 1.0), rng.uniform(*st.hedge_height)
        if st.hedge_segment > 0 and length > st.hedge_segment:  # pieces that follow a curving sidewalk
            k = int(math.ceil(length / st.hedge_segment))
            for a in (np.arange(k) + 0.5) * (length / k) - length / 2:
                j = min(max(round(i + a), 0), s.L)
                qj = s.P[j] + sgn * s.n[j] * (walk + hd / 2 + 0.15)
                pl.col.box(VEGETATION, qj[0], qj[1], pl.z(qj) - 0.2, length / k + 0.1, hd, height, s.yaw[j])
        else:
            pl.col.box(VEGETATION, q[0], q[1], pl.z(q) - 0.2, length, hd, height, yaw)
    elif setback > 0.7 and u_ < st.hedge_share + st.bush_share:
        for _ in range(rng.integers(3, 8)):
            rb = rng.uniform(0.5, 1.4)
            q = q0 + n_out * (walk + 0.15 + rb * rng.uniform(0.7, 1.5)) + t * rng.uniform(-wl / 2, wl / 2)
            _bush(pl.col, rng, q, pl.z(q), rb)


def _lot_gap(pl: _Placer, s: _Street, sgn: float, j: int, walk, setback, depth, gap) -> None:
    """Between two lots: a fence along the sidewalk, trees and bushes (driveways and yards)."""
    rng, st = pl.rng, pl.st
    q0, t, n_out, yaw = s.P[j], s.t[j], sgn * s.n[j], s.yaw[j]
    if rng.random() < st.fence_share:
        q = q0 + n_out * (walk + 0.4)
        pl.col.box(FENCE, q[0], q[1], pl.z(q) - 0.2, gap, 0.08, rng.uniform(1.2, 2.0), yaw)
    if rng.random() < st.gap_tree_share:
        for _ in range(rng.integers(1, 3)):
            q = q0 + n_out * (walk + setback + rng.uniform(1, depth)) + t * rng.uniform(-gap / 2, gap / 2)
            _tree(pl.col, rng, q, pl.z(q), big=True, low_crown=True)
    for _ in range(rng.integers(0, 4)):
        q = q0 + n_out * (walk + rng.uniform(0.8, setback + depth)) + t * rng.uniform(-gap / 2, gap / 2)
        _bush(pl.col, rng, q, pl.z(q), 1.5)


def _garden(pl: _Placer, s: _Street, sgn: float, sv: float, frontage: float, walk: float, setback: float) -> None:
    """Bushes in the front garden of one lot (KITTI-like profiles): between the sidewalk and the facade, low
    enough to be seen from the street. Drawn from a generator of their own, keyed by the road and the lot."""
    st = pl.st
    rng = np.random.default_rng([st.seed_salt, 71, s.road.id, int(sgn > 0), int(sv * 10)])
    depth = max(setback, 1.0) + 1.5
    for _ in range(rng.poisson(st.garden_bushes_per_10m * frontage / 10)):
        a = sv + rng.uniform(0, frontage)
        i = min(max(round(a), 0), s.L)
        rb = rng.uniform(*st.garden_bush_size)
        q = s.P[i] + sgn * s.n[i] * (walk + 0.2 + rng.uniform(0, depth) + rb * 0.5)
        _bush(pl.col, rng, q, pl.z(q), rb)


def _lots(pl: _Placer, s: _Street, sgn: float, walk: float, base_setback: float, road_height: float) -> None:
    """Lots along one side: parks or buildings, each with its verge, and the gaps between them."""
    rng, st = pl.rng, pl.st
    sv = s.cu + rng.uniform(0, 4)
    while sv < s.L - s.cv - 4:
        wl = rng.uniform(*st.lot_width)
        gap = 0.0 if rng.random() < st.no_gap_share else rng.uniform(*st.lot_gap)
        mid_s = sv + wl / 2
        if mid_s > s.L - s.cv:
            break
        setback = max(0.3, base_setback + rng.uniform(-1.0, 1.0))
        depth = rng.uniform(*st.building_depth)
        i = min(max(round(mid_s), 0), s.L)
        front = walk + setback
        q0, t, n_out, yaw = s.P[i], s.t[i], sgn * s.n[i], s.yaw[i]
        if rng.random() < st.park_lot_share:
            _park_lot(pl, q0, t, n_out, front, wl, depth)
        elif st.lot_building_share >= 1.0 or rng.random() < st.lot_building_share:
            _built_lot(pl, q0, t, n_out, yaw, front, walk, wl, depth, road_height)
        _verge(pl, s, sgn, i, walk, setback, wl, gap)
        if gap > 0:
            _lot_gap(pl, s, sgn, min(max(round(sv + wl + gap / 2), 0), s.L), walk, setback, depth, gap)
        if st.garden_bushes_per_10m > 0:
            _garden(pl, s, sgn, sv, wl + gap, walk, setback)
        sv += wl + gap


def _street_scenery(pl: _Placer, graph: RoadGraph) -> None:
    """Every road, both sides: lamps, kerb trees, parked cars, pedestrians, lots."""
    for r in sorted(graph.roads.values(), key=lambda r: r.id):
        s = _street(graph, r)
        if s is None:
            continue
        tree_lined = pl.rng.random() < pl.st.tree_lined_share
        road_height = pl.rng.uniform(*pl.st.building_height)
        for side, sgn in ((0, 1.0), (1, -1.0)):
            kerb = r.width / 2 + PARKING_WIDTH * r.parking[side]
            walk = kerb + r.sidewalk
            base_setback = pl.rng.uniform(*pl.st.setback)
            _street_lamps(pl, s, sgn, kerb)
            if tree_lined:
                _kerb_trees(pl, s, sgn, kerb)
            if r.parking[side]:
                _parked_cars(pl, s, sgn)
            _pedestrians(pl, s, sgn, kerb)
            _lots(pl, s, sgn, walk, base_setback, road_height)


def _filler(pl: _Placer, fr: _Frame, dist: np.ndarray) -> None:
    """Trees, bushes and small buildings on open ground away from the streets (the blocks' insides)."""
    rng, st, col = pl.rng, pl.st, pl.col
    step, gres = st.filler_spacing, st.ground_res
    fx, fy = np.meshgrid(np.arange(fr.bx0, fr.bx1, step), np.arange(fr.by0, fr.by1, step))
    cand = np.stack([fx.ravel(), fy.ravel()], 1) + rng.uniform(-step / 2, step / 2, (fx.size, 2))
    ci = np.clip(((cand[:, 1] - fr.by0) / gres).astype(int), 0, dist.shape[0] - 1)
    cj = np.clip(((cand[:, 0] - fr.bx0) / gres).astype(int), 0, dist.shape[1] - 1)
    dc = dist[ci, cj]
    cand = cand[(dc > st.filler_clearance) & (dc < st.ground_reach - 5)]
    kinds = rng.random(len(cand))
    if st.filler_share < 1.0:  # thinned with its own generator: the kept candidates draw as before
        keep = np.random.default_rng([st.seed_salt, len(cand)]).random(len(cand)) < st.filler_share
        cand, kinds = cand[keep], kinds[keep]
    for q, u_ in zip(cand, kinds):
        z = pl.z(q)
        if u_ < st.filler_tree_share:
            _tree(col, rng, q, z, big=True, low_crown=True)
        elif u_ < st.filler_tree_share + st.filler_bush_share:
            _bush(col, rng, q, z, 2.0)
        else:
            col.box(BUILDING, q[0], q[1], z - 0.5, rng.uniform(6, 16), rng.uniform(6, 12), rng.uniform(4, 14), rng.uniform(0, np.pi))


def _traffic_lights(pl: _Placer, graph: RoadGraph) -> None:
    """A pole with a head on the right of every approach to a signalled junction, some with a mast arm."""
    col = pl.col
    for nd in sorted(graph.nodes.values(), key=lambda n: n.id):
        if not nd.traffic_light:
            continue
        for b in graph.branches(nd.id):
            r = graph.roads[b.road]
            P = resample_polyline(r.oriented(nd.id), 0.5)
            k0 = int((junction_disc_radius(graph, nd.id) + 1.5) / 0.5)
            if len(P) <= k0 + 2:
                continue
            tt = P[k0 + 1] - P[k0]
            tt /= np.linalg.norm(tt)
            nn = np.array([-tt[1], tt[0]])
            # traffic arriving at the node drives on the nn side (right-hand traffic): its right kerb
            park = r.parking[0] if r.u == nd.id else r.parking[1]
            reach = r.width / 2 + PARKING_WIDTH * park + 0.7
            p = P[k0] + nn * reach
            z = pl.z(p)
            yw = math.atan2(tt[1], tt[0])
            if r.lanes >= 4 or pl.rng.random() < pl.st.mast_arm_share:  # a mast arm over the lanes, a second head
                col.prism(POLE, p[0], p[1], z - 0.3, 0.13, 6.0)
                arm_c = p - nn * (reach / 2)
                col.box(POLE, arm_c[0], arm_c[1], z + 5.3, 0.2, reach + 0.5, 0.2, yw, low=False)
                hc = p - nn * (reach * 0.7)
                col.box(SIGN, hc[0], hc[1], z + 4.3, 0.4, 0.35, 1.0, yw, low=False)
            col.prism(POLE, p[0], p[1], z - 0.3, 0.1, 3.3)
            col.box(SIGN, p[0], p[1], z + 2.3, 0.4, 0.35, 1.0, yw)


def _moving_traffic(pl: _Placer, graph: RoadGraph, seed: int) -> None:
    """Cars driving on the far lane (moving-car 252) and people walking on sidewalks (moving-person 254), from
    their own generator (the static layers draw as without them). Frozen in time: each scan sees them where they
    are; the map database drops both classes, so they only occlude and add points, as in SemanticKITTI."""
    st = pl.st
    if st.moving_cars_per_100m <= 0 and st.moving_pedestrians_per_100m <= 0:
        return
    own = _Placer(pl.col, np.random.default_rng([seed, st.seed_salt, 252]), st, pl.ground)
    own._inst = pl._inst
    rng = own.rng
    for r in sorted(graph.roads.values(), key=lambda r: r.id):
        s = _street(graph, r)
        if s is None:
            continue
        n = rng.poisson(st.moving_cars_per_100m * max(s.L - s.cu - s.cv, 0) / 100)
        for sv in rng.uniform(s.cu, max(s.cu, s.L - s.cv), n):
            sgn = 1.0 if rng.random() < 0.5 else -1.0  # right-hand traffic: +n side drives towards u
            p, yw = s.at(sv, r.lane_width / 2, sgn)
            _car(own.col, rng, p, own.z(p), yw + (np.pi if sgn > 0 else 0.0), own.next_inst(MOVING_CAR), MOVING_CAR)
        if st.moving_pedestrians_per_100m > 0:
            for side, sgn in ((0, 1.0), (1, -1.0)):
                _pedestrians(own, s, sgn, r.width / 2 + PARKING_WIDTH * r.parking[side], MOVING_PERSON,
                             st.moving_pedestrians_per_100m)


def build_world(graph: RoadGraph, ground: GroundModel, st: ScenerySettings, seed: int,
                keep_xy: np.ndarray | None = None) -> World:
    """The labelled geometry of a world. ``keep_xy`` (N, 2): the ego path, kept clear of objects."""
    rng = np.random.default_rng([seed, st.seed_salt])
    fr = _world_frame(graph, keep_xy, st)
    raster = _draw_raster(graph, keep_xy, st, rng, fr.origin, (fr.H, fr.W))
    ground_mesh, dist = _ground_mesh(raster, ground, fr, st, rng)
    pl = _Placer(_Collector(), rng, st, ground)
    _street_scenery(pl, graph)
    _filler(pl, fr, dist)
    _traffic_lights(pl, graph)
    _moving_traffic(pl, graph, seed)
    objects, nobj = _finalise(pl.col, raster, fr.origin, st.raster_res, keep_xy, st, rng)
    if st.forecourt > 0:
        raster[raster == _FORECOURT] = st.forecourt_class
    if st.carriageway_parking_class not in (PARKING, ROAD):
        raster[raster == _KERB_PARKING] = st.carriageway_parking_class
    stats = {"raster_px": int(raster.size), "ground_triangles": int(len(ground_mesh.F)), "objects": nobj,
             "triangles": int(len(ground_mesh.F) + sum(len(m.F) for m in objects.values()))}
    return World(ground_mesh, objects, raster, (float(fr.origin[0]), float(fr.origin[1])), st.raster_res, ground, stats)


def _tree(col: _Collector, rng, p, z, big: bool = False, low_crown: bool = False, crown=(1.8, 3.4)):
    """A trunk and an irregular crown. Street trees (``low_crown`` False) keep their crown above 2.8 m so a
    car passes under; trees in yards and parks may carry their crown down to 1 m. ``crown``: the radius range
    of a tree that is not ``big``."""
    rc = rng.uniform(2.2, 4.2) if big else rng.uniform(*crown)
    rz = rc * rng.uniform(0.8, 1.3)
    bottom = rng.uniform(0.8, 2.2) if low_crown else rng.uniform(2.8, 3.8)
    trunk_h = bottom + 0.5 * rz
    col.prism(TRUNK, p[0], p[1], z - 0.3, rng.uniform(0.11, 0.22), trunk_h + 0.3 + 0.3 * rz)
    col.ellipsoid(VEGETATION, p[0], p[1], z + trunk_h + 0.5 * rz, rc, rc * rng.uniform(0.85, 1.15), rz, low=low_crown)


def _bush(col: _Collector, rng, p, z, rmax: float):
    r = rng.uniform(0.6 * rmax, rmax)
    col.ellipsoid(VEGETATION, p[0], p[1], z + 0.15, r, r * rng.uniform(0.7, 1.3), r * rng.uniform(0.6, 1.0))


def _car(col: _Collector, rng, p, z, yaw, inst, cls: int = CAR):
    L, W = rng.uniform(3.9, 4.9), rng.uniform(1.7, 1.9)
    body = rng.uniform(0.75, 0.95)
    col.box(cls, p[0], p[1], z + 0.22, L, W, body, yaw, inst)
    cab = L * rng.uniform(0.45, 0.6)
    off = rng.uniform(-0.4, 0.1) * L * 0.25
    c = p + off * np.array([math.cos(yaw), math.sin(yaw)])
    col.box(cls, c[0], c[1], z + 0.22 + body, cab, W * 0.9, rng.uniform(0.45, 0.65), yaw, inst)
    for fx in (-0.32, 0.32):
        for fy in (-0.42, 0.42):
            w = p + np.array([math.cos(yaw), math.sin(yaw)]) * fx * L + np.array([-math.sin(yaw), math.cos(yaw)]) * fy * W
            col.prism(cls, w[0], w[1], z - 0.05, 0.32, 0.4, inst)


def _building(col: _Collector, rng, p, t, n_out, yaw, front, walk, width, depth, height, z):
    """A lot's building: 1-3 facade segments with their own setback and height, bays, a roof storey."""
    nseg = int(rng.choice([1, 2, 3], p=[0.4, 0.4, 0.2]))
    edges = np.sort(rng.uniform(-width / 2, width / 2, nseg - 1))
    bounds = np.r_[-width / 2, edges, width / 2]
    for a, b in zip(bounds[:-1], bounds[1:]):
        w = b - a
        if w < 3.0:
            continue
        fs = front + max(0.0, rng.normal(0, 0.6))
        h = height * rng.uniform(0.85, 1.15)
        c = p + t * (a + b) / 2 + n_out * (fs + depth / 2)
        col.box(BUILDING, c[0], c[1], z - 0.5, w, depth, h + 0.5, yaw)
        if rng.random() < 0.5 and h > 8:
            c2 = p + t * (a + b) / 2 + n_out * (fs + depth / 2 + 1.0)
            col.box(BUILDING, c2[0], c2[1], z + h, max(1.0, w - 2.0), max(1.0, depth - 3.0), rng.uniform(1.5, 3.0), yaw, low=False)
        if rng.random() < 0.6 and fs - walk > 1.2 and w > 5:
            for _ in range(rng.integers(1, 3)):
                bw = rng.uniform(1.8, min(4.0, w - 1))
                bx = rng.uniform(a + bw / 2, b - bw / 2)
                bz = rng.uniform(0.0, 3.5) if rng.random() < 0.5 else 0.0
                c3 = p + t * bx + n_out * (fs - 0.45)
                col.box(BUILDING, c3[0], c3[1], z + bz - 0.3, bw, 0.9, rng.uniform(2.5, max(2.6, h - bz - 1.0)), yaw)


def _finalise(col: _Collector, raster, origin, res, keep_xy, st: ScenerySettings, rng):
    """Drop primitives that would stand on a carriageway (buildings: or a sidewalk) or come within
    ``keep_out`` of the ego path (a car or person is dropped whole), then make one mesh per class."""
    H, W = raster.shape

    def cls_at(xy):
        ix = np.clip(((xy[..., 0] - origin[0]) / res).astype(np.int64), 0, W - 1)
        iy = np.clip(((xy[..., 1] - origin[1]) / res).astype(np.int64), 0, H - 1)
        return raster[iy, ix]

    tree = cKDTree(keep_xy) if keep_xy is not None and len(keep_xy) else None
    arrays, keeps = {}, {}
    paved = (ROAD, LANE, PARKING)
    for kind in ("box", "prism", "ellipsoid"):
        A = col.arrays(kind)
        cls = A[:, 0].astype(int)
        x, y = A[:, 1], A[:, 2]
        sx, sy, yaw, low = A[:, 4], A[:, 5], A[:, 7], A[:, 9] > 0
        keep = np.ones(len(A), bool)
        if kind == "box":  # footprint: a 3 x 3 grid of points over the box
            u = np.array([-0.5, 0.0, 0.5])
            gu, gv = np.meshgrid(u, u)
            c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
            lx, ly = gu.ravel()[None] * sx[:, None], gv.ravel()[None] * sy[:, None]
            under = cls_at(np.stack([x[:, None] + lx * c - ly * s, y[:, None] + lx * s + ly * c], -1))
            solid = np.isin(cls, (BUILDING, FENCE, VEGETATION)) & low
            keep &= ~(solid & np.isin(under, paved + (SIDEWALK, _KERB_PARKING)).any(1))
            keep &= ~((cls == CAR) & ~np.isin(under[:, 4], (PARKING, ROAD, _KERB_PARKING)))
            rad = 0.5 * np.hypot(sx, sy)
        else:
            under = cls_at(np.stack([x, y], 1))
            keep &= ~(low & np.isin(under, paved + (_KERB_PARKING,)) & ~np.isin(cls, (CAR, MOVING_CAR)))
            rad = np.maximum(sx, sy)
        if tree is not None:
            margin = np.where(np.isin(cls, (CAR, MOVING_CAR)), st.keep_out, st.keep_out + 0.3)
            d, _ = tree.query(np.stack([x, y], 1))
            # distance from the path to the object's outline, conservatively its circumscribed circle
            # (boxes: the half width across, since boxes run along the road)
            reach = np.where(np.full(len(A), kind == "box"), 0.5 * np.minimum(sx, sy), rad)
            keep &= ~(low & (d < reach + margin))
        arrays[kind], keeps[kind] = A, keep
    for c_ in INSTANCE_CLASSES:  # a car or person is kept whole or not at all
        bad = set()
        for kind, A in arrays.items():
            m = (A[:, 0].astype(int) == c_) & ~keeps[kind]
            bad |= set(A[m, 8].astype(int).tolist())
        if bad:
            for kind, A in arrays.items():
                keeps[kind] &= ~((A[:, 0].astype(int) == c_) & np.isin(A[:, 8].astype(int), sorted(bad)))
    pieces: dict[int, list[Mesh]] = {}
    nobj: dict[str, int] = {}
    templates = {"box": (_BOX_V, _BOX_F), "prism": (_PRISM_V, _PRISM_F), "ellipsoid": (_ICO_V, _ICO_F)}
    for kind, A in arrays.items():
        A = A[keeps[kind]]
        for c_ in np.unique(A[:, 0].astype(int)):
            B = A[A[:, 0].astype(int) == c_]
            TV, TF = templates[kind]
            jit = rng.uniform(0.85, 1.15, (len(B), len(TV), 1)) if kind == "ellipsoid" else None
            pieces.setdefault(int(c_), []).append(_instance_mesh(TV, TF, B[:, 4:7], B[:, 7], B[:, 1:4], B[:, 8], jitter=jit))
            nobj[class_name(c_)] = nobj.get(class_name(c_), 0) + len(B)
    objects = {}
    for c_, ms in sorted(pieces.items()):
        offs = np.cumsum([0] + [len(m.V) for m in ms[:-1]])
        V = np.concatenate([m.V for m in ms])
        F = np.concatenate([m.F + o for m, o in zip(ms, offs)]).astype(np.uint32)
        inst = np.concatenate([m.inst for m in ms]) if c_ in INSTANCE_CLASSES else np.zeros(len(F), np.uint16)
        objects[c_] = Mesh(V, F, inst)
    nobj["car_instances"] = int(len(np.unique(objects[CAR].inst))) if CAR in objects else 0
    return objects, nobj
