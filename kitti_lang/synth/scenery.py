"""World geometry from a road graph: ground, class raster and labelled meshes, ready for the LiDAR.

A :class:`World` holds

- ``ground``: one heightfield mesh (1 m grid, only within ``ground_reach`` of a road) that follows a
  :class:`GroundModel` (smooth base height, e.g. the trajectory's elevation) plus small roughness and a
  kerb lift on sidewalks and verges. A flat plane would stall KISS-ICP; this one is not flat.
- ``raster``: SemanticKITTI class of the ground at 0.2 m (road 40, parking 44, sidewalk 48, lane marking
  60, terrain 72). The LiDAR labels ground hits by looking their (x, y) up here.
- ``objects``: one merged triangle mesh per class id (building 50, fence 51, vegetation 70, trunk 71,
  car 10, person 30, pole 80, traffic-light head 81), each triangle with an instance id (cars, persons).

Placement follows a road cross-section: carriageway, optional parking strips, kerb, sidewalk, a setback
verge (terrain, hedges, fences, trees), then lots of buildings with varied widths, heights, setbacks and
facade steps (segmented facades keep ICP from sliding along walls). Nothing is placed within
``keep_out`` metres of the ego trajectory, so the replayed sensor never sits inside an object.
All randomness comes from ``numpy.random.default_rng`` seeded by the caller: same seed, same world.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from pydantic import BaseModel, ConfigDict

from kitti_lang.data.labels import class_name
from kitti_lang.synth.roadgraph import PARKING_WIDTH, RoadGraph, resample_polyline

SENSOR_HEIGHT = 1.73  # HDL-64E mount height above the ground on the KITTI car (m)

ROAD, PARKING, SIDEWALK, LANE, TERRAIN = 40, 44, 48, 60, 72
BUILDING, FENCE, VEGETATION, TRUNK, CAR, PERSON, POLE, SIGN = 50, 51, 70, 71, 10, 30, 80, 81
INSTANCE_CLASSES = (CAR, PERSON)


class ScenerySettings(BaseModel):
    """Scenery knobs (metres, shares in [0, 1])."""

    model_config = ConfigDict(extra="forbid", frozen=True)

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


# ---------------------------------------------------------------------------------------------------------
# ground height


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

    @classmethod
    def from_poses(cls, velo2world: np.ndarray, bounds, res: float = 4.0, sensor_height: float = SENSOR_HEIGHT,
                   lateral_cap: float = 25.0) -> "GroundModel":
        """Ground that passes ``sensor_height`` below every pose, tilted like the car, blended between poses
        (inverse-distance weights over the 8 nearest samples of the path)."""
        from scipy.spatial import cKDTree

        P = velo2world[:, :3, 3]
        d = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(P[:, :2], axis=0), axis=1))]
        pick = np.unique(np.searchsorted(d, np.arange(0.0, d[-1] + 1e-9, 2.0)).clip(0, len(P) - 1))
        up = velo2world[pick, :3, 2]
        g = P[pick] - sensor_height * up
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


def _draw_raster(graph: RoadGraph, keep_xy: np.ndarray | None, st: ScenerySettings, rng, origin, shape):
    import cv2

    res = st.raster_res
    SH = 4  # cv2 sub-pixel bits

    def px(P):
        return np.round(((P - origin) / res) * (1 << SH)).astype(np.int32).reshape(-1, 1, 2)

    img = np.full(shape, TERRAIN, np.uint8)
    roads = sorted(graph.roads.values(), key=lambda r: r.id)
    dense = {r.id: resample_polyline(r.centreline, 1.0) for r in roads}
    # sidewalks and parking strips, per side, as bands between offset curves
    for cls_pass in ("sidewalk", "parking"):
        for r in roads:
            P = dense[r.id]
            _, n, _ = _side_frames(P)
            for side, sgn in ((0, 1.0), (1, -1.0)):
                kerb = r.width / 2 + PARKING_WIDTH * r.parking[side]
                if cls_pass == "sidewalk":
                    d1, d2, c = kerb, kerb + r.sidewalk, SIDEWALK
                else:
                    if not r.parking[side]:
                        continue
                    # SemanticKITTI labels most kerbside parking lanes road; marked bays are parking
                    d1, d2, c = r.width / 2 - 0.2, kerb, PARKING if rng.random() < st.parking_bay_share else ROAD
                poly = np.vstack([P + sgn * d1 * n, (P + sgn * d2 * n)[::-1]])
                cv2.fillPoly(img, [px(poly)], int(c), lineType=cv2.LINE_8, shift=SH)
        if cls_pass == "sidewalk":  # fill the outer corner where a road bends at a node
            for nd in graph.nodes.values():
                if graph.degree(nd.id) == 2:
                    rr = max(graph.roads[k].width / 2 + max(graph.roads[k].parking) * PARKING_WIDTH + graph.roads[k].sidewalk
                             for k in graph._incident[nd.id])
                    cv2.circle(img, tuple(px(nd.xy).ravel()), int(rr / res * (1 << SH)), SIDEWALK, -1, cv2.LINE_8, SH)
    for r in roads:
        cv2.polylines(img, [px(dense[r.id])], False, ROAD, max(1, int(round(r.width / res))), cv2.LINE_8, SH)
    for nd in graph.nodes.values():
        if graph.degree(nd.id) >= 2:
            cv2.circle(img, tuple(px(nd.xy).ravel()), int(junction_disc_radius(graph, nd.id) / res * (1 << SH)), ROAD, -1, cv2.LINE_8, SH)
    if keep_xy is not None and len(keep_xy) > 1:
        cv2.polylines(img, [px(keep_xy)], False, ROAD, max(1, int(round(2.0 / res))), cv2.LINE_8, SH)
    # lane markings: dashed centre line, optional edge lines, stop lines and zebras at signalled junctions
    marks = np.zeros(shape, np.uint8)
    for r in roads:
        P = dense[r.id]
        if len(P) < 3 or rng.random() > st.marking_share:
            continue
        _, n, _ = _side_frames(P)
        s = np.arange(len(P), dtype=float)
        cu = junction_disc_radius(graph, r.u) + 2.0 if graph.degree(r.u) >= 2 else 1.0
        cv_ = junction_disc_radius(graph, r.v) + 2.0 if graph.degree(r.v) >= 2 else 1.0
        inside = (s > cu) & (s < s[-1] - cv_)
        dash = inside & ((s % 9.0) < 3.0)
        runs = np.flatnonzero(np.diff(np.r_[0, dash.astype(np.int8), 0]))
        lines = [P[a:b] for a, b in zip(runs[::2], runs[1::2]) if b - a >= 2]
        if rng.random() < 0.4:
            for sgn in (1.0, -1.0):
                E = P + sgn * (r.width / 2 - 0.3) * n
                runs2 = np.flatnonzero(np.diff(np.r_[0, inside.astype(np.int8), 0]))
                lines += [E[a:b] for a, b in zip(runs2[::2], runs2[1::2]) if b - a >= 2]
        if lines:
            cv2.polylines(marks, [px(L) for L in lines], False, 1, 1, cv2.LINE_8, SH)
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
            cv2.polylines(marks, [px(np.vstack([P[k0], P[k0] + n * hw]))], False, 1, 2, cv2.LINE_8, SH)
            # zebra just outside the stop line
            for q in np.arange(-hw + 0.4, hw - 0.2, 1.0):
                c0 = P[k0] + t * 1.5 + n * q
                cv2.polylines(marks, [px(np.vstack([c0, c0 + t * 3.0]))], False, 1, 2, cv2.LINE_8, SH)
    img[(marks > 0) & (img == ROAD)] = LANE
    return img


def build_world(graph: RoadGraph, ground: GroundModel, st: ScenerySettings, seed: int,
                keep_xy: np.ndarray | None = None) -> World:
    """The labelled geometry of a world. ``keep_xy`` (N, 2): the ego path, kept clear of objects."""
    import cv2

    rng = np.random.default_rng([seed, 9001])
    res = st.raster_res
    bx0, by0, bx1, by1 = graph.bounds(margin=st.ground_reach)
    if keep_xy is not None and len(keep_xy):
        bx0, by0 = min(bx0, keep_xy[:, 0].min() - 20), min(by0, keep_xy[:, 1].min() - 20)
        bx1, by1 = max(bx1, keep_xy[:, 0].max() + 20), max(by1, keep_xy[:, 1].max() + 20)
    gres = st.ground_res
    bx0, by0 = math.floor(bx0 / gres) * gres, math.floor(by0 / gres) * gres
    W = int(math.ceil((bx1 - bx0) / res)) + 1
    H = int(math.ceil((by1 - by0) / res)) + 1
    origin = np.array([bx0, by0])
    raster = _draw_raster(graph, keep_xy, st, rng, origin, (H, W))

    # ---------------- ground heightfield ----------------
    f = int(round(gres / res))
    nxv, nyv = (W - 1) // f + 1, (H - 1) // f + 1
    coarse = raster[: (nyv - 1) * f + 1: f, : (nxv - 1) * f + 1: f]
    paved = (coarse != TERRAIN).astype(np.uint8)
    dist = cv2.distanceTransform(1 - paved, cv2.DIST_L2, 5) * gres
    near = dist <= st.ground_reach
    gx, gy = np.meshgrid(bx0 + gres * np.arange(nxv), by0 + gres * np.arange(nyv))
    base = ground.height(np.stack([gx.ravel(), gy.ravel()], 1)).reshape(gx.shape)
    noise = rng.standard_normal(gx.shape)
    import scipy.ndimage as ndi

    fine = ndi.gaussian_filter(noise, 0.8)
    fine /= max(fine.std(), 1e-9)
    mid = ndi.gaussian_filter(rng.standard_normal(gx.shape), 4.0)
    mid /= max(mid.std(), 1e-9)
    road_like = np.isin(coarse, (ROAD, LANE, PARKING))
    rough = np.where(road_like, st.road_roughness, st.verge_roughness) * fine + 0.03 * mid
    lift = np.where(coarse == SIDEWALK, st.kerb_height, np.where(coarse == TERRAIN, st.kerb_height + 0.03, 0.0))
    Zg = base + rough + lift
    cell = near[:-1, :-1] | near[1:, :-1] | near[:-1, 1:] | near[1:, 1:]
    iy, ix = np.nonzero(cell)
    vid = lambda yy, xx: yy * nxv + xx  # noqa: E731
    a, b, c, d = vid(iy, ix), vid(iy, ix + 1), vid(iy + 1, ix + 1), vid(iy + 1, ix)
    F = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)]).astype(np.int64)
    used, inv = np.unique(F, return_inverse=True)
    Vall = np.stack([gx.ravel(), gy.ravel(), Zg.ravel()], 1)
    ground_mesh = Mesh(Vall[used].astype(np.float32), inv.reshape(-1, 3).astype(np.uint32))

    def zbase(xy):
        return ground.height(np.atleast_2d(xy))

    # ---------------- objects ----------------
    col = _Collector()
    inst_counter = {CAR: 0, PERSON: 0}

    def next_inst(c):
        inst_counter[c] += 1
        return inst_counter[c]

    for r in sorted(graph.roads.values(), key=lambda r: r.id):
        P = resample_polyline(r.centreline, 1.0)
        if len(P) < 4:
            continue
        t, n, yaw = _side_frames(P)
        L = len(P) - 1
        cu = (junction_disc_radius(graph, r.u) + 3.0) if graph.degree(r.u) >= 2 else 0.0
        cv_ = (junction_disc_radius(graph, r.v) + 3.0) if graph.degree(r.v) >= 2 else 0.0
        tree_lined = rng.random() < st.tree_lined_share
        road_height = rng.uniform(*st.building_height)

        def at(sv, off, sgn):
            i = int(np.clip(round(sv), 0, L))
            p = P[i] + sgn * off * n[i]
            return p, yaw[i]

        for side, sgn in ((0, 1.0), (1, -1.0)):
            kerb = r.width / 2 + PARKING_WIDTH * r.parking[side]
            walk = kerb + r.sidewalk
            base_setback = rng.uniform(*st.setback)
            # street lamps
            sv = rng.uniform(0, st.lamp_spacing[1]) + cu
            while sv < L - cv_:
                p, yw = at(sv, kerb + 0.5, sgn)
                h = rng.uniform(6.5, 9.0)
                col.prism(POLE, p[0], p[1], zbase(p)[0] - 0.3, 0.11, h + 0.3)
                arm = p - sgn * n[int(round(sv))] * 0.9
                col.box(POLE, arm[0], arm[1], zbase(p)[0] + h - 0.15, 0.25, 1.8, 0.15, yw, low=False)
                sv += rng.uniform(*st.lamp_spacing)
            # kerb-side trees
            if tree_lined:
                sv = rng.uniform(2, st.tree_spacing[1]) + cu
                while sv < L - cv_:
                    p, _ = at(sv, kerb + 0.9, sgn)
                    _tree(col, rng, p, zbase(p)[0])
                    sv += rng.uniform(*st.tree_spacing)
            # parked cars
            if r.parking[side]:
                sv = cu + rng.uniform(0, 3)
                while sv < L - cv_ - 3:
                    slot = rng.uniform(5.4, 7.5)
                    if rng.random() < st.parking_occupancy:
                        p, yw = at(sv + slot / 2, r.width / 2 + PARKING_WIDTH / 2, sgn)
                        _car(col, rng, p, zbase(p)[0], yw + (np.pi if rng.random() < 0.5 else 0.0) + rng.normal(0, 0.03), next_inst(CAR))
                    sv += slot
            # pedestrians
            npd = rng.poisson(st.pedestrians_per_100m * max(L - cu - cv_, 0) / 100)
            for sv in np.sort(rng.uniform(cu, max(cu, L - cv_), npd)):
                p, _ = at(sv, kerb + rng.uniform(0.5, max(0.6, r.sidewalk - 0.4)), sgn)
                h = rng.uniform(1.55, 1.9)
                z = zbase(p)[0]
                i_ = next_inst(PERSON)
                col.prism(PERSON, p[0], p[1], z - 0.1, 0.2, h * 0.82 + 0.1, i_)
                col.ellipsoid(PERSON, p[0], p[1], z + h * 0.9, 0.11, 0.11, 0.12, i_)
            # lots: buildings, parks, verges
            sv = cu + rng.uniform(0, 4)
            while sv < L - cv_ - 4:
                wl = rng.uniform(*st.lot_width)
                gap = 0.0 if rng.random() < 0.45 else rng.uniform(1.0, 8.0)
                mid_s = sv + wl / 2
                if mid_s > L - cv_:
                    break
                setback = max(0.3, base_setback + rng.uniform(-1.0, 1.0))
                depth = rng.uniform(*st.building_depth)
                i = int(np.clip(round(mid_s), 0, L))
                front = walk + setback
                if rng.random() < st.park_lot_share:
                    for _ in range(rng.integers(4, 11)):
                        q = P[i] + sgn * n[i] * (front + rng.uniform(0, depth + 8)) + t[i] * rng.uniform(-wl / 2, wl / 2)
                        if rng.random() < 0.6:
                            _tree(col, rng, q, zbase(q)[0], big=True, low_crown=True)
                        else:
                            _bush(col, rng, q, zbase(q)[0], 1.8)
                else:
                    h = float(np.clip(road_height * rng.uniform(0.7, 1.3), *st.building_height))
                    _building(col, rng, P[i], t[i], sgn * n[i], yaw[i], front, walk, wl, depth, h, zbase(P[i])[0])
                    back = front + depth + rng.uniform(4.0, 12.0)
                    if rng.random() < st.back_row_share:  # a second row behind (courtyards, the next street)
                        _building(col, rng, P[i], t[i], sgn * n[i], yaw[i], back, back, wl * rng.uniform(0.7, 1.1),
                                  rng.uniform(8.0, 16.0), float(np.clip(h * rng.uniform(0.8, 1.4), *st.building_height)), zbase(P[i])[0])
                    elif rng.random() < 0.8:
                        for _ in range(rng.integers(2, 5)):
                            q = P[i] + sgn * n[i] * (back + rng.uniform(0, 6)) + t[i] * rng.uniform(-wl / 2, wl / 2)
                            _tree(col, rng, q, zbase(q)[0], big=True, low_crown=True)
                if setback > 3.0 and rng.random() < st.yard_tree_share:  # a front-yard tree
                    q = P[i] + sgn * n[i] * (walk + setback / 2) + t[i] * rng.uniform(-wl / 3, wl / 3)
                    _tree(col, rng, q, zbase(q)[0], big=True, low_crown=True)
                # verge in front of the lot: hedge, bushes or grass
                u_ = rng.random()
                if setback > 0.7 and u_ < st.hedge_share:
                    hd = min(setback - 0.2, rng.uniform(0.6, 1.4))
                    q = P[i] + sgn * n[i] * (walk + hd / 2 + 0.15)  # hedges line the sidewalk
                    col.box(VEGETATION, q[0], q[1], zbase(q)[0] - 0.2, (wl + gap) * rng.uniform(0.7, 1.0), hd,
                            rng.uniform(1.0, 2.6), yaw[i])
                elif setback > 0.7 and u_ < st.hedge_share + st.bush_share:
                    for _ in range(rng.integers(3, 8)):
                        rb = rng.uniform(0.5, 1.4)
                        q = P[i] + sgn * n[i] * (walk + 0.15 + rb * rng.uniform(0.7, 1.5)) + t[i] * rng.uniform(-wl / 2, wl / 2)
                        _bush(col, rng, q, zbase(q)[0], rb)
                if gap > 0:
                    j = int(np.clip(round(sv + wl + gap / 2), 0, L))
                    if rng.random() < st.fence_share:
                        q = P[j] + sgn * n[j] * (walk + 0.4)
                        col.box(FENCE, q[0], q[1], zbase(q)[0] - 0.2, gap, 0.08, rng.uniform(1.2, 2.0), yaw[j])
                    if rng.random() < 0.75:
                        for _ in range(rng.integers(1, 3)):
                            q = P[j] + sgn * n[j] * (walk + setback + rng.uniform(1, depth)) + t[j] * rng.uniform(-gap / 2, gap / 2)
                            _tree(col, rng, q, zbase(q)[0], big=True, low_crown=True)
                    for _ in range(rng.integers(0, 4)):
                        q = P[j] + sgn * n[j] * (walk + rng.uniform(0.8, setback + depth)) + t[j] * rng.uniform(-gap / 2, gap / 2)
                        _bush(col, rng, q, zbase(q)[0], 1.5)
                sv += wl + gap

    # filler: trees, bushes and small buildings on open ground away from the streets (the blocks' insides)
    step = st.filler_spacing
    fx, fy = np.meshgrid(np.arange(bx0, bx1, step), np.arange(by0, by1, step))
    cand = np.stack([fx.ravel(), fy.ravel()], 1) + rng.uniform(-step / 2, step / 2, (fx.size, 2))
    ci = np.clip(((cand[:, 1] - by0) / gres).astype(int), 0, dist.shape[0] - 1)
    cj = np.clip(((cand[:, 0] - bx0) / gres).astype(int), 0, dist.shape[1] - 1)
    dc = dist[ci, cj]
    cand = cand[(dc > st.filler_clearance) & (dc < st.ground_reach - 5)]
    kinds = rng.random(len(cand))
    for q, u_ in zip(cand, kinds):
        z = zbase(q)[0]
        if u_ < 0.65:
            _tree(col, rng, q, z, big=True, low_crown=True)
        elif u_ < 0.9:
            _bush(col, rng, q, z, 2.0)
        else:
            col.box(BUILDING, q[0], q[1], z - 0.5, rng.uniform(6, 16), rng.uniform(6, 12), rng.uniform(4, 14), rng.uniform(0, np.pi))

    # traffic lights: a pole with a head on the right of every approach to a signalled junction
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
            z = zbase(p)[0]
            yw = math.atan2(tt[1], tt[0])
            if r.lanes >= 4 or rng.random() < 0.4:  # a mast arm over the lanes with a second head
                col.prism(POLE, p[0], p[1], z - 0.3, 0.13, 6.0)
                arm_c = p - nn * (reach / 2)
                col.box(POLE, arm_c[0], arm_c[1], z + 5.3, 0.2, reach + 0.5, 0.2, yw, low=False)
                hc = p - nn * (reach * 0.7)
                col.box(SIGN, hc[0], hc[1], z + 4.3, 0.4, 0.35, 1.0, yw, low=False)
            col.prism(POLE, p[0], p[1], z - 0.3, 0.1, 3.3)
            col.box(SIGN, p[0], p[1] , z + 2.3, 0.4, 0.35, 1.0, yw)

    objects, nobj = _finalise(col, raster, origin, res, keep_xy, st, rng)
    stats = {"raster_px": int(raster.size), "ground_triangles": int(len(ground_mesh.F)), "objects": nobj,
             "triangles": int(len(ground_mesh.F) + sum(len(m.F) for m in objects.values()))}
    return World(ground_mesh, objects, raster, (float(origin[0]), float(origin[1])), res, ground, stats)


def _tree(col: _Collector, rng, p, z, big: bool = False, low_crown: bool = False):
    """A trunk and an irregular crown. Street trees (``low_crown`` False) keep their crown above 2.8 m so a
    car passes under; trees in yards and parks may carry their crown down to 1 m."""
    rc = rng.uniform(2.2, 4.2) if big else rng.uniform(1.8, 3.4)
    rz = rc * rng.uniform(0.8, 1.3)
    bottom = rng.uniform(0.8, 2.2) if low_crown else rng.uniform(2.8, 3.8)
    trunk_h = bottom + 0.5 * rz
    col.prism(TRUNK, p[0], p[1], z - 0.3, rng.uniform(0.11, 0.22), trunk_h + 0.3 + 0.3 * rz)
    col.ellipsoid(VEGETATION, p[0], p[1], z + trunk_h + 0.5 * rz, rc, rc * rng.uniform(0.85, 1.15), rz, low=low_crown)


def _bush(col: _Collector, rng, p, z, rmax: float):
    r = rng.uniform(0.6 * rmax, rmax)
    col.ellipsoid(VEGETATION, p[0], p[1], z + 0.15, r, r * rng.uniform(0.7, 1.3), r * rng.uniform(0.6, 1.0))


def _car(col: _Collector, rng, p, z, yaw, inst):
    L, W = rng.uniform(3.9, 4.9), rng.uniform(1.7, 1.9)
    body = rng.uniform(0.75, 0.95)
    col.box(CAR, p[0], p[1], z + 0.22, L, W, body, yaw, inst)
    cab = L * rng.uniform(0.45, 0.6)
    off = rng.uniform(-0.4, 0.1) * L * 0.25
    c = p + off * np.array([math.cos(yaw), math.sin(yaw)])
    col.box(CAR, c[0], c[1], z + 0.22 + body, cab, W * 0.9, rng.uniform(0.45, 0.65), yaw, inst)
    for fx in (-0.32, 0.32):
        for fy in (-0.42, 0.42):
            w = p + np.array([math.cos(yaw), math.sin(yaw)]) * fx * L + np.array([-math.sin(yaw), math.cos(yaw)]) * fy * W
            col.prism(CAR, w[0], w[1], z - 0.05, 0.32, 0.4, inst)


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
    from scipy.spatial import cKDTree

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
            keep &= ~(solid & np.isin(under, paved + (SIDEWALK,)).any(1))
            keep &= ~((cls == CAR) & ~np.isin(under[:, 4], (PARKING, ROAD)))
            rad = 0.5 * np.hypot(sx, sy)
        else:
            under = cls_at(np.stack([x, y], 1))
            keep &= ~(low & np.isin(under, paved) & (cls != CAR))
            rad = np.maximum(sx, sy)
        if tree is not None:
            margin = np.where(cls == CAR, st.keep_out, st.keep_out + 0.3)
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
