"""Rerun recordings of a replay (the only module in kitti-lang that imports ``rerun``).

Entity tree (one ``step`` timeline; static data logged once)::

    /                    AnnotationContext (static): SemanticKITTI classes + BEV channels (see below)
    world                RIGHT_HAND_Z_UP (static)
    world/map            Points3D, SemanticKITTI class ids, voxel-downsampled (static)
    world/route/<name>   LineStrips3D, e.g. the ground-truth route "gt" (static)
    world/trajectory     LineStrips3D, the executed trajectory so far
    world/ego            Transform3D of the virtual pose, per step
    world/ego/car        Boxes3D, the car's footprint (static, moves with world/ego)
    world/ego/path       LineStrips3D, the planned path (ego frame)
    world/ego/waypoint   Points3D, the predicted waypoint (ego frame)
    bev/semantic         SegmentationImage of the BEV
    bev/path, bev/waypoint, bev/ego   the same in BEV pixel coordinates
    token                TextDocument, the current instruction token
    info                 TextDocument, the step's extras; numeric ones also as Scalars under metrics/<key>

Class colours come from ONE AnnotationContext built from :mod:`kitti_lang.data.labels`: SemanticKITTI class
ids as they are (``SEMANTIC_KITTI_CLASSES``, for the map points) and the BEV channels at
``BEV_CLASS_OFFSET + channel`` (``BEV_CHANNELS`` / ``CHANNEL_COLOURS``, for the BEV image, which is logged
as uint16 ``channel + BEV_CLASS_OFFSET``). The two id ranges cannot collide (SemanticKITTI ids are < 260).

Heights: world-frame data is drawn at the road, ``ground_z`` (default ``-KITTI_LIDAR_HEIGHT``: the world
frame is the velodyne frame of frame 0, 1.73 m above the road).
"""

from __future__ import annotations

import math
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any
from collections.abc import Mapping

import numpy as np

from kitti_lang.bev.spec import KITTI_LIDAR_HEIGHT, BevSpec
from kitti_lang.data.labels import BEV_CHANNELS, CHANNEL_COLOURS, SEMANTIC_KITTI_CLASSES
from kitti_lang.viz.errors import VizError

BEV_CLASS_OFFSET = 1000
COLOURS = {  # fixed overlay colours (not classes)
    "route": (40, 200, 255), "trajectory": (255, 60, 60), "path": (0, 255, 255), "waypoint": (255, 255, 255),
    "ego": (255, 255, 0), "car": (255, 255, 0),
}


def annotation_classes() -> list[tuple[int, str, tuple[int, int, int]]]:
    """(id, label, RGB) for every SemanticKITTI class and every BEV channel (offset by BEV_CLASS_OFFSET)."""
    out = [(cid, name, rgb) for cid, (name, rgb) in sorted(SEMANTIC_KITTI_CLASSES.items())]
    out += [(BEV_CLASS_OFFSET + i, f"bev:{name}", CHANNEL_COLOURS[name]) for i, name in enumerate(BEV_CHANNELS)]
    return out


def _check(arr, shape: tuple, name: str, dtype=np.float64) -> np.ndarray:
    """Check ``arr`` against ``shape`` (None = any length) or raise naming the bad shape."""
    a = np.asarray(arr, dtype=dtype)
    ok = a.ndim == len(shape) and all(want is None or got == want for got, want in zip(a.shape, shape))
    if not ok:
        text = "(" + ", ".join("N" if s is None else str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"
        raise VizError(f"Expected {name} with shape {text}, got array of shape {a.shape}")
    return a


def voxel_downsample(points: np.ndarray, voxel_m: float, max_points: int) -> np.ndarray:
    """Indices of one point per ``voxel_m`` voxel (the first in input order), then an even stride down to
    ``max_points``: deterministic."""
    if len(points) == 0:
        return np.zeros(0, np.int64)
    keys = np.floor(points / voxel_m).astype(np.int64)
    _, first = np.unique(keys, axis=0, return_index=True)
    idx = np.sort(first)
    if len(idx) > max_points:
        idx = idx[np.linspace(0, len(idx) - 1, max_points).astype(np.int64)]
    return idx


class RerunLogger:
    """Writes a replay to an ``.rrd`` file (see the module docs for what goes where).

    ``spec`` is the BEV's grid (for drawing paths on the BEV image); the map is voxel-downsampled to
    ``map_voxel_m`` and at most ``map_max_points`` points.
    """

    def __init__(self, path: str | Path, app_id: str = "kitti-lang", recording_id: str | None = None, *,
                 spec: BevSpec | None = None, ground_z: float = -KITTI_LIDAR_HEIGHT, map_voxel_m: float = 0.4,
                 map_max_points: int = 200_000, car_size_m: tuple[float, float] = (4.5, 1.8)):
        import rerun as rr
        import rerun.blueprint as rrb

        self._rr = rr
        self.path = Path(path)
        self.spec = spec or BevSpec()
        self.ground_z = float(ground_z)
        self.map_voxel_m = float(map_voxel_m)
        self.map_max_points = int(map_max_points)
        self._closed = False
        self._step: int | None = None
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise VizError(f"{self.path.parent}: cannot create the recording's folder ({e})") from None
        self.rec = rr.RecordingStream(app_id, recording_id=recording_id)
        self.rec.set_log_time_enabled(False)  # only the step timeline: a replay has no wall-clock meaning
        self.rec.set_log_tick_enabled(False)
        blueprint = rrb.Blueprint(
            rrb.Horizontal(
                rrb.Spatial3DView(origin="world", name="world"),
                rrb.Vertical(rrb.Spatial2DView(origin="bev", name="BEV"),
                             rrb.TextDocumentView(origin="token", name="token"),
                             rrb.TextDocumentView(origin="info", name="info"),
                             row_shares=[4, 1, 2]),
                column_shares=[3, 2]),
            collapse_panels=True)
        try:
            self.rec.save(self.path, default_blueprint=blueprint)
        except Exception as e:  # rerun raises plain exceptions for unwritable paths
            raise VizError(f"{self.path}: cannot write the recording ({e})") from None
        log = self.rec.log
        log("/", rr.AnnotationContext(annotation_classes()), static=True)
        log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        length, width = car_size_m
        log("world/ego/car", rr.Boxes3D(centers=[[0.0, 0.0, self.ground_z + 0.75]],
                                        half_sizes=[[length / 2, width / 2, 0.75]], colors=[COLOURS["car"]]),
            static=True)

    # ---- static ------------------------------------------------------------------------------------------
    def log_map(self, points_world: np.ndarray, class_ids: np.ndarray) -> None:
        rr = self._rr
        pts = _check(points_world, (None, 3), "points_world", np.float32)
        ids = _check(class_ids, (len(pts),), "class_ids", np.int64)
        keep = voxel_downsample(pts, self.map_voxel_m, self.map_max_points)
        self.rec.log("world/map", rr.Points3D(pts[keep], class_ids=ids[keep].astype(np.uint16), radii=0.06),
                     static=True)

    def log_route(self, xy_world: np.ndarray, name: str = "gt") -> None:
        rr = self._rr
        xy = _check(xy_world, (None, 2), "route xy_world")
        if not name or "/" in name:
            raise VizError(f"route name must be a non-empty word without '/', got {name!r}")
        self.rec.log(f"world/route/{name}", rr.LineStrips3D([self._lift(xy, 0.05)], radii=0.15,
                                                           colors=[COLOURS["route"]], labels=[name]), static=True)

    # ---- per step ----------------------------------------------------------------------------------------
    def log_step(self, step: int, pose_world: tuple[float, float, float], bev: np.ndarray,
                 waypoint_ego: np.ndarray, path_ego: np.ndarray, token: str | None,
                 info: Mapping[str, Any] | None = None) -> None:
        rr = self._rr
        pose = _check(pose_world, (3,), "pose_world (x, y, yaw)")
        grid = np.asarray(bev)
        if grid.shape != self.spec.shape or not np.issubdtype(grid.dtype, np.integer):
            raise VizError(f"Expected bev as integer channel indices with shape {self.spec.shape}, "
                           f"got {grid.dtype} array of shape {grid.shape}")
        wp = _check(waypoint_ego, (2,), "waypoint_ego")
        path = np.asarray(path_ego, dtype=np.float64)
        if path.ndim != 2 or path.shape[1] < 2:
            raise VizError(f"Expected path_ego with shape (M, 3) (or (M, 2)), got array of shape {path.shape}")
        step = int(step)
        self._step = step
        self.rec.set_time("step", sequence=step)
        log = self.rec.log
        x, y, yaw = (float(v) for v in pose)
        log("world/ego", rr.Transform3D(translation=[x, y, 0.0],
                                        rotation_axis_angle=rr.RotationAxisAngle(axis=[0, 0, 1], radians=yaw)))
        log("world/ego/path", rr.LineStrips3D([self._lift(path[:, :2], 0.1)], radii=0.08, colors=[COLOURS["path"]]))
        log("world/ego/waypoint", rr.Points3D(self._lift(wp[None], 0.1), radii=0.4, colors=[COLOURS["waypoint"]]))
        log("bev/semantic", rr.SegmentationImage(grid.astype(np.uint16) + BEV_CLASS_OFFSET))
        log("bev/path", rr.LineStrips2D([self._pixels(path[:, :2])], radii=0.6, colors=[COLOURS["path"]]))
        log("bev/waypoint", rr.Points2D(self._pixels(wp[None]), radii=2.5, colors=[COLOURS["waypoint"]]))
        log("bev/ego", rr.Points2D(self._pixels(np.zeros((1, 2))), radii=2.0, colors=[COLOURS["ego"]]))
        log("token", rr.TextDocument(token if token else "(no token)"))
        info = dict(info or {})
        lines = [f"step {step}: pose ({x:.2f}, {y:.2f}, {math.degrees(yaw):.1f} deg)"]
        for key in sorted(info):
            value = info[key]
            lines.append(f"{key}: {value}")
            if isinstance(value, (bool, int, float, np.integer, np.floating)) and math.isfinite(float(value)):
                log(f"metrics/{key}", rr.Scalars(float(value)))
        log("info", rr.TextDocument("\n".join(lines)))

    def log_trajectory(self, xy_world: np.ndarray) -> None:
        """On the step timeline at the last logged step (static if no step was logged yet)."""
        rr = self._rr
        xy = _check(xy_world, (None, 2), "trajectory xy_world")
        strip = rr.LineStrips3D([self._lift(xy, 0.08)], radii=0.12, colors=[COLOURS["trajectory"]])
        self.rec.log("world/trajectory", strip, static=self._step is None)

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        self.rec.flush()
        self.rec.disconnect()

    def __enter__(self) -> "RerunLogger":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # ---- helpers -----------------------------------------------------------------------------------------
    def _lift(self, xy: np.ndarray, dz: float) -> np.ndarray:
        return np.column_stack([xy[:, 0], xy[:, 1], np.full(len(xy), self.ground_z + dz)]).astype(np.float32)

    def _pixels(self, xy_ego: np.ndarray) -> np.ndarray:
        """Ego-frame points -> BEV image coordinates (u = column, v = row; pixel (c, r) spans [c, c+1))."""
        rc = self.spec.ego_xy_to_rowcol_f(xy_ego)
        return np.stack([rc[:, 1], rc[:, 0]], 1).astype(np.float32)


def rerun_cli() -> str:
    """Path of the ``rerun`` command next to this Python (the venv's bin), else on PATH."""
    here = Path(sys.executable).parent / "rerun"
    if here.is_file():
        return str(here)
    found = shutil.which("rerun")
    if found is None:
        raise VizError(f"the rerun CLI was not found in {here.parent} or on PATH; install rerun-sdk into this "
                       "environment (it provides the 'rerun' command)")
    return found


def verify_recording(path: str | Path, timeout_s: float = 120.0) -> None:
    """Run ``rerun rrd verify`` on ``path``; raise :class:`VizError` with its output if it fails."""
    path = Path(path)
    if not path.is_file():
        raise VizError(f"{path}: no such recording")
    cmd = [rerun_cli(), "rrd", "verify", str(path)]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s)
    except subprocess.TimeoutExpired:
        raise VizError(f"{path}: 'rerun rrd verify' did not finish in {timeout_s:g} s") from None
    if proc.returncode != 0:
        out = (proc.stdout + proc.stderr).strip()
        raise VizError(f"{path}: 'rerun rrd verify' failed (exit {proc.returncode}):\n{out}")
