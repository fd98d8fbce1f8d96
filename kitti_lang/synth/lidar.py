"""Simulated Velodyne HDL-64E on open3d's RaycastingScene (the only module of kitti-lang importing open3d).

Geometry as on the KITTI car: 64 lasers in two blocks (upper 32 from +2.0 to -8.33 deg, lower 32 from
-8.87 to -24.8 deg), ``columns`` azimuth steps per turn (2000: 0.18 deg, as measured on KITTI 00), 120 m range. Each laser has a
small fixed azimuth and elevation calibration offset, and every sweep starts at one of 8 azimuth phases,
so rings do not repeat exactly from frame to frame (a LiDAR whose rings sit still on the ground can fool
ICP into standing still). Per point: Gaussian range noise, random dropout (more at long range and low
reflectance), a reflectance drawn per class around values measured on real SemanticKITTI scans and
dimmed with range and incidence, and the SemanticKITTI label ``class | instance << 16``.

Points are returned in the velodyne frame, ordered laser by laser (top first), each ring counter-clockwise
from azimuth 0, like KITTI's files. A sweep is taken at one pose (KITTI odometry scans are motion
compensated), so no deskewing is needed.
"""

from __future__ import annotations

from typing import ClassVar, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from kitti_lang.synth.scenery import INSTANCE_CLASSES, World

# fields added after generator synth-1 (left out of records and cache keys while at their default)
_LATER_FIELDS = frozenset({"elevations_deg", "body_blind", "reflectance_model", "label_jitter", "unlabelled_share",
                           "laser_z_offset", "mount_pitch"})

# (mean, std) reflectance per class, measured on SemanticKITTI 00 scans 0-2 (kitti-lang ../shared/kitti)
REFLECTANCE = {40: (0.21, 0.11), 44: (0.24, 0.11), 48: (0.30, 0.08), 60: (0.45, 0.15), 72: (0.31, 0.12),
               50: (0.43, 0.15), 51: (0.33, 0.14), 70: (0.33, 0.13), 71: (0.31, 0.14), 10: (0.15, 0.19),
               30: (0.25, 0.12), 80: (0.20, 0.17), 81: (0.55, 0.22)}
REFLECTANCE.update({252: REFLECTANCE[10], 254: REFLECTANCE[30]})  # moving car / person: as their static twins

# reflectance_model "kitti": (mean, std) of the non-zero reflectance and the share of returns read as 0 within
# 20 m, per class, measured on the same real scans; beyond, asphalt at grazing incidence reads 0 more and more
# (real 00: road 10 % zero within 20 m, 18 % at 20-30 m, 85 % at 30-40 m) and so do far objects (26 % at 40-60 m)
KITTI_REFLECTANCE = {40: (0.246, 0.085, 0.104), 44: (0.31, 0.07, 0.006), 48: (0.308, 0.069, 0.013),
                     60: (0.40, 0.159, 0.022), 72: (0.371, 0.072, 0.01), 50: (0.454, 0.138, 0.022),
                     51: (0.316, 0.113, 0.01), 70: (0.366, 0.102, 0.008), 71: (0.379, 0.115, 0.01),
                     10: (0.245, 0.194, 0.512), 30: (0.25, 0.12, 0.05), 80: (0.272, 0.143, 0.255),
                     81: (0.308, 0.12, 0.022)}
KITTI_REFLECTANCE.update({252: KITTI_REFLECTANCE[10], 254: KITTI_REFLECTANCE[30]})
# reflectance_model "kitti": the non-zero reflectance per class as drawn, by inverse transform of its quantiles at
# p = 0.005, 0.05, 0.10, ..., 0.95, 0.995 (KITTI_QUANTILE_P), measured on the same real scans (returns within 20 m,
# each divided by the model's range dimming 1 - 0.25 t / 120): the real per-class distributions are skewed and
# peaked (sidewalk: IQR 0.073 where a normal of the same std has 0.093), and a normal clipped at 0 adds returns of
# reflectance 0 that KITTI's zero shares above already count (car: 10 % more). Classes without a table (fewer than
# 300 real returns: person, sign; unlabelled) keep the normal (mean, std) of KITTI_REFLECTANCE.
KITTI_QUANTILE_P = (0.005, *(i / 20 for i in range(1, 20)), 0.995)
KITTI_REFLECTANCE_QUANTILES = {
    40: (0.030, 0.071, 0.113, 0.165, 0.183, 0.194, 0.212, 0.233, 0.253, 0.263, 0.273, 0.276, 0.284, 0.294, 0.298,
         0.305, 0.315, 0.326, 0.344, 0.365, 0.445),  # road, 82,248 returns
    44: (0.051, 0.182, 0.224, 0.256, 0.276, 0.294, 0.297, 0.305, 0.310, 0.316, 0.325, 0.327, 0.335, 0.345, 0.347,
         0.356, 0.366, 0.375, 0.387, 0.407, 0.513),  # parking, 9,718
    48: (0.051, 0.175, 0.223, 0.263, 0.281, 0.293, 0.294, 0.303, 0.305, 0.314, 0.323, 0.325, 0.333, 0.340, 0.345,
         0.354, 0.364, 0.374, 0.385, 0.404, 0.485),  # sidewalk, 73,047
    60: (0.051, 0.172, 0.225, 0.263, 0.284, 0.303, 0.316, 0.334, 0.347, 0.364, 0.375, 0.394, 0.407, 0.426, 0.456,
         0.495, 0.532, 0.586, 0.667, 0.727, 0.778),  # lane marking, 2,527
    72: (0.187, 0.259, 0.292, 0.310, 0.322, 0.334, 0.350, 0.354, 0.364, 0.373, 0.382, 0.393, 0.401, 0.405, 0.422,
         0.427, 0.444, 0.456, 0.475, 0.509, 0.599),  # terrain, 3,875
    50: (0.113, 0.255, 0.306, 0.330, 0.350, 0.368, 0.384, 0.398, 0.414, 0.431, 0.449, 0.470, 0.490, 0.511, 0.534,
         0.563, 0.600, 0.636, 0.674, 0.716, 0.788),  # building, 46,050
    51: (0.131, 0.167, 0.188, 0.208, 0.219, 0.240, 0.260, 0.271, 0.292, 0.302, 0.313, 0.333, 0.344, 0.354, 0.374,
         0.386, 0.407, 0.458, 0.501, 0.567, 0.660),  # fence, 511
    70: (0.122, 0.214, 0.254, 0.278, 0.295, 0.308, 0.324, 0.335, 0.345, 0.356, 0.368, 0.379, 0.390, 0.401, 0.416,
         0.432, 0.451, 0.472, 0.505, 0.552, 0.719),  # vegetation, 59,658
    71: (0.155, 0.208, 0.240, 0.271, 0.299, 0.312, 0.327, 0.340, 0.352, 0.365, 0.381, 0.393, 0.406, 0.424, 0.444,
         0.468, 0.488, 0.521, 0.567, 0.615, 0.701),  # trunk, 1,753
    10: (0.020, 0.041, 0.071, 0.091, 0.102, 0.132, 0.152, 0.164, 0.183, 0.193, 0.204, 0.224, 0.254, 0.264, 0.275,
         0.294, 0.305, 0.345, 0.431, 0.761, 1.007),  # car, 4,417
    80: (0.030, 0.071, 0.101, 0.122, 0.142, 0.162, 0.182, 0.202, 0.217, 0.238, 0.263, 0.283, 0.303, 0.324, 0.344,
         0.365, 0.390, 0.428, 0.476, 0.573, 0.688),  # pole, 1,152
}
KITTI_REFLECTANCE_QUANTILES[252] = KITTI_REFLECTANCE_QUANTILES[10]
# reflectance_model "kitti": car paint is specular, so a car's share of returns read as 0 grows with the incidence
# angle (real 00 frames 0-2, 10,393 car returns with a planar neighbourhood, incidence from the PCA normal of the
# 12 nearest car returns: |cos| < 0.2 78 %, 0.2-0.4 65 %, 0.4-0.6 43 %, 0.6-0.8 39 %, > 0.8 32 %; buildings,
# vegetation, road and sidewalk show no such trend). It replaces the cars' flat zero share of KITTI_REFLECTANCE
# (which, applied to the twin's cars, mostly flanks passed at normal incidence, gave 53 % where real has 36 %).
KITTI_CAR_ZERO_COS = (0.1, 0.3, 0.5, 0.7, 0.9)  # |cos| of the incidence angle, bin centres
KITTI_CAR_ZERO_SHARE = (0.78, 0.65, 0.43, 0.39, 0.32)
_SPECULAR = (10, 252)
_ASPHALT = (40, 44, 60)


class LidarSpec(BaseModel):
    """Sensor model (angles in degrees, distances in metres)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    upper: tuple[float, float] = (2.0, -8.33)
    lower: tuple[float, float] = (-8.87, -24.8)
    beams_per_block: int = 32
    columns: int = 2000  # 0.18 deg: the median azimuth step of KITTI 00's scans
    max_range: float = 120.0
    min_range: float = 2.5
    range_noise: float = 0.02
    dropout: float = 0.02
    far_dropout: float = 0.15  # extra dropout probability at max_range (linear in range)
    laser_az_jitter: float = 0.05
    laser_el_jitter: float = 0.03
    seed: int = 64
    phases: int = 8  # sweep start angles (fractions of an azimuth step) drawn per frame
    # --- KITTI-like sensor effects (off in the clean profile)
    elevations_deg: tuple[float, ...] | None = Field(
        None, description="per-laser elevations (deg, top first), e.g. measured on real scans; replaces upper/lower")
    laser_z_offset: tuple[float, float] | None = Field(
        None, description="height (m) of the upper / lower block's lasers above the sensor origin: a laser's returns "
                          "then appear at a range-dependent elevation, as KITTI's do")
    body_blind: tuple[float, float, float, float] | None = Field(
        None, description="the ego car's body as a box in the sensor frame (x_min, x_max, y_half, z_top, m): rays "
                          "that reach z_top inside its footprint hit the car and return nothing")
    reflectance_model: Literal["class", "kitti"] = Field(
        "class", description="class: per-class (mean, std) incl. zeros; kitti: non-zero (mean, std) per class and "
                             "KITTI's returns of reflectance 0 (per class, more on far asphalt)")
    label_jitter: float = Field(0.0, ge=0, description="std (m) of where a ground return's class is looked up: "
                                                        "annotation noise at class boundaries")
    unlabelled_share: float = Field(0.0, ge=0, le=1, description="returns labelled unlabeled (0), as annotators leave some")
    mount_pitch: float | None = Field(
        None, ge=-5, le=5, description="twins: pitch (deg, + = nose down) of the sensor's forward axis against the road "
                                       "under it; the scans are then cast with the sensor levelled on the twin's ground "
                                       "(pitch and roll of its slope) and pitched by this much, not with the pose's "
                                       "orientation. None: the pose's orientation (every profile: with a pitch, the scans "
                                       "disagree with poses/NN.txt by the attitude difference and a map database built "
                                       "from them misregisters)")

    later_fields: ClassVar[frozenset] = _LATER_FIELDS

    @model_validator(mode="after")
    def _elevation_count(self):
        if self.elevations_deg is not None and len(self.elevations_deg) != 2 * self.beams_per_block:
            raise ValueError(f"elevations_deg has {len(self.elevations_deg)} values; the sensor has "
                             f"{2 * self.beams_per_block} lasers (2 x beams_per_block)")
        return self

    def elevations(self) -> np.ndarray:
        if self.elevations_deg is not None:
            return np.asarray(self.elevations_deg, np.float64)
        return np.r_[np.linspace(*self.upper, self.beams_per_block), np.linspace(*self.lower, self.beams_per_block)]

    @property
    def n_rays(self) -> int:
        return 2 * self.beams_per_block * self.columns


class LidarSimulator:
    """Casts HDL-64E sweeps into a :class:`World`. ``scan(velo2world, key)`` is deterministic in (world, key)."""

    def __init__(self, world: World, spec: LidarSpec | None = None, nthreads: int = 0):
        import open3d as o3d
        import open3d.core as o3c

        self._o3c = o3c
        self.world = world
        self.spec = spec = spec or LidarSpec()
        self.nthreads = nthreads
        scene = o3d.t.geometry.RaycastingScene()
        self.gid_class: list[int] = []
        self.inst_luts: list[np.ndarray | None] = []
        g = world.ground
        scene.add_triangles(o3c.Tensor(g.V), o3c.Tensor(g.F))
        self.gid_class.append(0)  # 0 = look the class up in the ground raster
        self.inst_luts.append(None)
        for cls, m in sorted(world.objects.items()):
            if len(m.F) == 0:
                continue
            scene.add_triangles(o3c.Tensor(np.ascontiguousarray(m.V, np.float32)), o3c.Tensor(np.ascontiguousarray(m.F, np.uint32)))
            self.gid_class.append(int(cls))
            self.inst_luts.append(m.inst.astype(np.uint32) if cls in INSTANCE_CLASSES else None)
        self.scene = scene
        self.cls_lut = np.array(self.gid_class + [0], dtype=np.uint32)  # last slot: miss
        rng = np.random.default_rng(spec.seed)
        el = np.deg2rad(spec.elevations() + rng.normal(0, spec.laser_el_jitter, 2 * spec.beams_per_block))
        self.laser_az = np.deg2rad(rng.normal(0, spec.laser_az_jitter, 2 * spec.beams_per_block))
        self.el = el
        az = np.arange(spec.columns) * (2 * np.pi / spec.columns)
        A = (az[None, :] + self.laser_az[:, None]).ravel()
        E = np.broadcast_to(el[:, None], (len(el), spec.columns)).ravel()
        ce = np.cos(E)
        # sensor-frame directions as three contiguous rows (BLAS-free per-frame rotation: a threaded BLAS call
        # on a (N, 3) x (3, 3) product is 100x slower than plain arithmetic on a busy machine), for
        # ``phases`` sweep start angles spread over one azimuth step
        self._dirs = [np.ascontiguousarray(np.stack([ce * np.cos(A + ph), ce * np.sin(A + ph), np.sin(E)]), np.float32)
                      for ph in (np.arange(spec.phases) + 0.5) * (2 * np.pi / spec.columns / spec.phases)]
        self._d0 = self._dirs[0]
        if spec.laser_z_offset is not None:  # per ray (laser-major order), float32
            per_laser = np.repeat(np.asarray(spec.laser_z_offset, np.float32), spec.beams_per_block)
            self._dz = np.ascontiguousarray(np.repeat(per_laser, spec.columns), np.float32)
        else:
            self._dz = None
        self._blind = [self._body_mask(d) for d in self._dirs] if spec.body_blind is not None else None
        self._tmp = np.empty(self._d0.shape[1], np.float32)
        self._wd = np.empty((3, self._d0.shape[1]), np.float32)  # world ray directions, one row per component
        self._wo = np.empty((3, self._d0.shape[1]), np.float32) if self._dz is not None else None  # laser origins
        self._rays = np.empty((self._d0.shape[1], 6), np.float32)
        self.refl_mean = np.zeros(256, np.float32)
        self.refl_std = np.zeros(256, np.float32)
        for c, (mu, sd) in REFLECTANCE.items():
            self.refl_mean[c], self.refl_std[c] = mu, sd
        self.refl_mean[0], self.refl_std[0] = 0.3, 0.1
        self.kref_mean, self.kref_std, self.kref_zero = (np.zeros(256, np.float32) for _ in range(3))
        for c, (mu, sd, z0) in KITTI_REFLECTANCE.items():
            self.kref_mean[c], self.kref_std[c], self.kref_zero[c] = mu, sd, z0
        self.kref_mean[0], self.kref_std[0] = 0.3, 0.1
        # inverse-CDF tables of "kitti" (256 classes x 21 quantiles; rows without a table stay NaN: normal draw)
        self.kref_q = np.full((256, len(KITTI_QUANTILE_P)), np.nan, np.float32)
        for c, q in KITTI_REFLECTANCE_QUANTILES.items():
            self.kref_q[c] = q
        self.kref_has_q = ~np.isnan(self.kref_q[:, 0])
        self._q_p = np.asarray(KITTI_QUANTILE_P, np.float32)
        self._specular = np.zeros(256, bool)
        self._specular[list(_SPECULAR)] = True
        self._asphalt = np.zeros(256, bool)
        self._asphalt[list(_ASPHALT)] = True
        # noise pools (drawn once from the spec seed); each sweep reads them at offsets drawn from its own key.
        # Drawing 2 x 130k normals per sweep would cost more than a quarter of the numpy time.
        n = self._d0.shape[1]
        self._pool_n = 4 * n
        self._normal = rng.standard_normal(self._pool_n + n, dtype=np.float32)
        self._uniform = rng.random(self._pool_n + n, dtype=np.float32)
        g0 = world.raster_origin
        self._r_origin = np.array(g0, np.float32)
        self._r_inv = np.float32(1.0 / world.raster_res)
        self._raster_flat = np.ascontiguousarray(world.raster).ravel()

    def _body_mask(self, d: np.ndarray) -> np.ndarray:
        """Rays (sensor frame, (3, N)) that hit the ego car's body: they reach ``z_top`` inside its footprint."""
        x0, x1, yh, zt = self.spec.body_blind
        down = d[2] < -1e-6
        top = zt - (self._dz if self._dz is not None else 0.0)  # the drop from the laser to the body's top
        s = np.where(down, top / np.where(down, d[2], -1.0), np.inf)
        x, y = d[0] * s, d[1] * s
        return down & (x > x0) & (x < x1) & (np.abs(y) < yh)

    def directions(self, phase: int = 0) -> np.ndarray:
        """Unit ray directions (64*columns, 3) in the sensor frame for sweep start angle number ``phase``."""
        return self._dirs[phase].T.copy()

    def scan(self, velo2world: np.ndarray, key: int) -> tuple[np.ndarray, np.ndarray]:
        """One sweep at pose ``velo2world`` (4x4). Returns (N, 4) float32 x, y, z, reflectance in the sensor
        frame and (N,) uint32 SemanticKITTI labels. ``key`` (e.g. the frame index) seeds the noise."""
        sp = self.spec
        rng = np.random.default_rng([sp.seed, int(key)])
        ph = int(rng.integers(sp.phases))
        o1, o2, o3 = (int(v) for v in rng.integers(0, self._pool_n, 3))
        M = np.asarray(velo2world[:3, :3], np.float32)
        o = np.asarray(velo2world[:3, 3], np.float32)
        d0, rays = self._dirs[ph], self._world_rays(ph, M, o)
        ans = self.scene.cast_rays(self._o3c.Tensor.from_numpy(rays), nthreads=self.nthreads)
        t = ans["t_hit"].numpy()
        n = len(t)
        # dropout grows linearly with range: keep if u > dropout + far_dropout * t / max_range
        keep = (t < sp.max_range) & (t > sp.min_range)
        keep &= self._uniform[o1:o1 + n] > np.float32(sp.dropout) + np.float32(sp.far_dropout / sp.max_range) * t
        if self._blind is not None:
            keep &= ~self._blind[ph]
        kitti_like = sp.label_jitter > 0 or sp.reflectance_model == "kitti" or sp.unlabelled_share > 0
        o4, o5 = (int(v) for v in rng.integers(0, self._pool_n, 2)) if kitti_like else (0, 0)
        idx = np.flatnonzero(keep)
        m = len(idx)
        th = np.take(t, idx) + self._normal[o2:o2 + m] * np.float32(sp.range_noise)
        gid = np.take(ans["geometry_ids"].numpy(), idx)
        cls = np.take(self.cls_lut, gid)
        self._ground_classes(cls, idx, gid, th, rays, o, o4, o5)
        label = self._instance_labels(cls, idx, gid, ans)
        if sp.unlabelled_share > 0:
            label[self._uniform[o5:o5 + m] < np.float32(sp.unlabelled_share)] = 0
        out = np.empty((m, 4), np.float32)
        for r_ in range(3):
            np.multiply(np.take(d0[r_], idx), th, out=out[:, r_])
        if self._dz is not None:
            out[:, 2] += np.take(self._dz, idx)
        o6, cos_car = 0, None
        if sp.reflectance_model == "kitti":
            o6 = int(rng.integers(0, self._pool_n))
            cos_car = self._car_incidence(cls, idx, ans)
        out[:, 3] = self._reflectance(cls, th, o3, o4, o6, cos_car)
        return out, label

    def _world_rays(self, ph: int, M: np.ndarray, o: np.ndarray) -> np.ndarray:
        """The (n, 6) ray buffer: origins (the lasers, or the sensor origin) and world directions of phase ``ph``.

        Each component is computed on a contiguous row (``self._wo``, ``self._wd``: kept for the ground lookup) and
        copied into the interleaved buffer once; the float32 operations and their order are those of writing the
        buffer's columns in place, so the rays are bit for bit the same, ~2x faster."""
        d0, tmp, rays, wo, wd = self._dirs[ph], self._tmp, self._rays, self._wo, self._wd
        for r_ in range(3):
            col = wd[r_]  # world direction component r_
            np.multiply(d0[0], M[r_, 0], out=col)
            np.multiply(d0[1], M[r_, 1], out=tmp)
            col += tmp
            np.multiply(d0[2], M[r_, 2], out=tmp)
            col += tmp
            rays[:, 3 + r_] = col
            if self._dz is not None:
                np.multiply(self._dz, M[r_, 2], out=wo[r_])
                wo[r_] += o[r_]
                rays[:, r_] = wo[r_]
            else:
                rays[:, r_] = o[r_]
        return rays

    def _ground_classes(self, cls, idx, gid, th, rays, o, o4: int, o5: int) -> None:
        """Ground hits (geometry 0) take the raster's class where they land (``label_jitter``: nearby), in place."""
        sp = self.spec
        ground = np.flatnonzero(gid == 0)
        if not len(ground):
            return
        gi = idx[ground]
        tg = th[ground]
        wd = self._wd  # = rays[:, 3:6].T, contiguous (see _world_rays)
        if self._dz is None:
            gx = o[0] - self._r_origin[0] + np.take(wd[0], gi) * tg
            gy = o[1] - self._r_origin[1] + np.take(wd[1], gi) * tg
        else:  # rays leave the lasers, above the origin (= rays[:, 0:2].T)
            gx = np.take(self._wo[0], gi) - self._r_origin[0] + np.take(wd[0], gi) * tg
            gy = np.take(self._wo[1], gi) - self._r_origin[1] + np.take(wd[1], gi) * tg
        if sp.label_jitter > 0:  # the annotator's boundary: where the class is read, not where the point is
            k = len(gi)
            gx = gx + self._normal[o4:o4 + k] * np.float32(sp.label_jitter)
            gy = gy + self._normal[o5:o5 + k] * np.float32(sp.label_jitter)
        ix = (gx * self._r_inv).astype(np.int32)
        iy = (gy * self._r_inv).astype(np.int32)
        H, W = self.world.raster.shape
        np.clip(ix, 0, W - 1, out=ix)
        np.clip(iy, 0, H - 1, out=iy)
        iy *= W
        iy += ix
        cls[ground] = np.take(self._raster_flat, iy)

    def _instance_labels(self, cls, idx, gid, ans) -> np.ndarray:
        """SemanticKITTI labels: class | instance << 16 for hits on cars and persons."""
        label = cls.copy()
        prim = None
        for g_id, lut in enumerate(self.inst_luts):
            if lut is None:
                continue
            sel = np.flatnonzero(gid == g_id)
            if len(sel):
                if prim is None:
                    prim = ans["primitive_ids"].numpy()
                label[sel] |= lut[prim[idx[sel]]] << 16
        return label

    def _car_incidence(self, cls, idx, ans) -> tuple[np.ndarray, np.ndarray] | None:
        """(returns on cars, |cos| of their incidence angle) from the hit triangle's normal, or None."""
        sel = np.flatnonzero(np.take(self._specular, cls))
        if not len(sel):
            return None
        gi = idx[sel]
        nrm = ans["primitive_normals"].numpy()[gi]
        wd = self._wd
        c = nrm[:, 0] * np.take(wd[0], gi) + nrm[:, 1] * np.take(wd[1], gi) + nrm[:, 2] * np.take(wd[2], gi)
        return sel, np.abs(c)

    def _reflectance(self, cls, th, o3: int, o4: int, o6: int = 0, cos_car=None) -> np.ndarray:
        """Reflectance per return: the class's mean and spread, dimmed a little with range (``kitti``: drawn from
        the class's real distribution where it has a quantile table, and KITTI's returns of reflectance 0)."""
        sp = self.spec
        m = len(cls)
        if sp.reflectance_model == "kitti":
            r = np.take(self.kref_mean, cls) + np.take(self.kref_std, cls) * self._normal[o3:o3 + m]
            sel = np.flatnonzero(np.take(self.kref_has_q, cls))
            if len(sel):  # inverse transform: u in [0, 1) -> linear between the quantiles (flat below / above the ends)
                u = np.take(self._uniform[o6:o6 + m], sel)
                r[sel] = self._quantile_draw(np.take(cls, sel), u)
        else:
            r = np.take(self.refl_mean, cls) + np.take(self.refl_std, cls) * self._normal[o3:o3 + m]
        r *= np.float32(1.0) - np.float32(0.25 / sp.max_range) * th
        np.clip(r, 0.0, 0.99, out=r)
        if sp.reflectance_model == "kitti":
            z = np.take(self.kref_zero, cls)
            if cos_car is not None:  # cars: the zero share of their incidence angle (specular paint)
                sel, cs = cos_car
                z[sel] = np.interp(cs, KITTI_CAR_ZERO_COS, KITTI_CAR_ZERO_SHARE).astype(np.float32)
            far = np.where(np.take(self._asphalt, cls), 0.95 * np.clip((th - 24.0) / 14.0, 0, 1), 0.8 * np.clip((th - 30.0) / 60.0, 0, 1))
            z = z + (1 - z) * far.astype(np.float32)
            r[self._uniform[o4:o4 + m] < z] = 0.0
        return r

    def _quantile_draw(self, cls: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Values of the classes' quantile tables at probabilities ``u`` (linear between the table's points)."""
        p = self._q_p
        k = np.clip(np.searchsorted(p, u, side="right") - 1, 0, len(p) - 2)
        p0, p1 = p[k], p[k + 1]
        f = np.clip((u - p0) / (p1 - p0), 0.0, 1.0).astype(np.float32)
        q0, q1 = self.kref_q[cls, k], self.kref_q[cls, k + 1]
        return q0 + (q1 - q0) * f
