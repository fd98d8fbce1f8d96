"""Rerun recordings of a replay (the only module in kitti-lang that imports ``rerun``).

**Time.** One ``step`` timeline for the whole recording: the *global* step index, the ``step`` column of
``steps.csv``. Routes follow each other on it without gaps (route k's steps come right after route k-1's last
step); ``route_step`` (the step within the route, from 1) is in the step's text and in ``steps.csv``.
**Routes.** Every route has its own entity, ``world/routes/<route id>/...``: its ground truth is drawn from
the start (dimmed), and while a route runs its ground truth is highlighted, its trajectory grows step by step,
and the other routes' ground truth and finished trajectories are dimmed.

Entity tree (static data logged once; everything else on the ``step`` timeline)::

    /                              AnnotationContext (static): SemanticKITTI classes + BEV channels (see below)
    world                          RIGHT_HAND_Z_UP (static)
    world/map                      Points3D, SemanticKITTI class ids, voxel-downsampled (static)
    world/routes/<id>/gt           LineStrips3D, the ground-truth route (geometry static; colour per route:
                                   highlighted while the route runs, dimmed otherwise)
    world/routes/<id>/waypoints    Points3D, the ground-truth waypoints (green once passed)
    world/routes/<id>/trajectory   LineStrips3D, the executed trajectory, growing step by step
    world/routes/<id>/outcome      Points3D + label where the route ended: "success" or the failure
    world/ego                      Transform3D of the virtual pose at the start of the step
    world/ego/car                  Boxes3D, the car's footprint (static, moves with world/ego)
    world/ego/path                 LineStrips3D, the planned path (ego frame)
    world/ego/waypoint             Points3D, the network's waypoint (ego frame)
    bev/semantic                   SegmentationImage of the BEV the network saw
    bev/gt, bev/path, bev/waypoint, bev/ego   the ground-truth route, plan, waypoint and ego in BEV pixels
    text/route                     TextDocument (markdown): route, instruction, NLE tokens, outcome once known
    text/pointer                   TextDocument (markdown): the token pointer (consumed, current, left; after
                                   the last token it says so and names the token the network is given)
    text/step                      TextDocument: the step's record (the steps.csv row)
    events                         TextLog: route start, pointer events, failed plans, outcome
    metrics/<group>/<column>       Scalars of the step's numeric record (groups: judge, scene, plan, pose,
                                   timing), one time-series view per group in the blueprint

Class colours come from ONE AnnotationContext built from :mod:`kitti_lang.data.labels`: SemanticKITTI class
ids as they are (``SEMANTIC_KITTI_CLASSES``, for the map points) and the BEV channels at
``BEV_CLASS_OFFSET + channel`` (``BEV_CHANNELS`` / ``CHANNEL_COLOURS``, for the BEV image, which is logged
as uint16 ``channel + BEV_CLASS_OFFSET``). The two id ranges cannot collide (SemanticKITTI ids are < 260).
The viewer replaces the colours that cannot be told apart (``VIEWER_COLOURS``): SemanticKITTI draws
pedestrians (255, 30, 30), traffic signs (255, 0, 0) and outliers (255, 0, 0) in nearly the same red.

Heights: world-frame data is drawn at the road, ``ground_z`` (default ``-KITTI_LIDAR_HEIGHT``: the world
frame is the velodyne frame of frame 0, 1.73 m above the road).
"""

from __future__ import annotations

import math
import shutil
import subprocess
import sys
from datetime import timedelta
from pathlib import Path
from typing import Any
from collections.abc import Mapping

import numpy as np

from kitti_lang.bev.spec import KITTI_LIDAR_HEIGHT, BevSpec
from kitti_lang.data.labels import BEV_CHANNELS, CHANNEL_COLOURS, SEMANTIC_KITTI_CLASSES
from kitti_lang.frames import world2ego_points_2d
from kitti_lang.viz.errors import VizError

BEV_CLASS_OFFSET = 1000
BATCH_BYTES = 4 << 20  # rows buffered before the recording writes them as chunks
# Viewer colours that replace SemanticKITTI's where two classes would look the same (pedestrian vs traffic
# light / sign, pedestrian vs outlier). Keys: BEV channel names and SemanticKITTI class names.
VIEWER_COLOURS: dict[str, tuple[int, int, int]] = {
    "traffic_light": (0, 60, 255), "traffic-sign": (0, 60, 255), "outlier": (120, 120, 120),
}
COLOURS = {  # fixed overlay colours (not classes), chosen apart from the class colours
    "route": (255, 255, 255), "route_dim": (105, 105, 105), "waypoint_passed": (0, 230, 0),
    "trajectory": (255, 120, 0), "trajectory_dim": (150, 100, 60), "path": (0, 255, 255), "waypoint": (0, 255, 255),
    "ego": (255, 255, 0), "car": (255, 255, 0), "success": (0, 230, 0), "failure": (255, 0, 0),
}
# steps.csv columns that are not plotted (the pose is drawn in 3D; step counters are the timeline)
_NOT_PLOTTED = {"step", "route_step", "x_world_m", "y_world_m"}
METRIC_GROUPS = ("judge", "scene", "plan", "pose", "timing")
# line colours of the series in one time-series view, in order of first appearance (rerun would pick them from
# a hash of the entity path, and gave dist_to_route_m and gt_waypoints_passed two near-identical reds)
SERIES_COLOURS = ((230, 60, 60), (40, 200, 80), (60, 140, 255), (255, 190, 0), (200, 90, 255), (0, 210, 210),
                  (255, 120, 170), (170, 170, 170), (150, 110, 40), (120, 255, 160))


def metric_group(key: str) -> str | None:
    """Which time-series view a numeric record field goes to (None: not plotted)."""
    if key in _NOT_PLOTTED:
        return None
    if key.startswith("ms_"):
        return "timing"
    if key.startswith("scene_"):
        return "scene"
    if key in ("dist_to_route_m", "gt_waypoints_passed", "tokens_consumed"):
        return "judge"
    if key == "yaw_world_rad":
        return "pose"
    return "plan"


def annotation_classes() -> list[tuple[int, str, tuple[int, int, int]]]:
    """(id, label, RGB) for every SemanticKITTI class and every BEV channel (offset by BEV_CLASS_OFFSET), with
    ``VIEWER_COLOURS`` replacing colours that look alike."""
    out = [(cid, name, VIEWER_COLOURS.get(name, rgb)) for cid, (name, rgb) in sorted(SEMANTIC_KITTI_CLASSES.items())]
    out += [(BEV_CLASS_OFFSET + i, f"bev:{name}", VIEWER_COLOURS.get(name, CHANNEL_COLOURS[name]))
            for i, name in enumerate(BEV_CHANNELS)]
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


def pointer_text(tokens: list[str], consumed: int, token: str | None) -> str:
    """The token pointer as markdown: consumed tokens struck through, the current one in bold brackets; after
    the last token it says that none is left and which token the network is given instead."""
    n = len(tokens)
    if n == 0:
        return f"**No tokens** (the NLE gave none): the network is given `{token}`."
    shown = []
    for i, t in enumerate(tokens):
        shown.append(f"~~{t}~~" if i < consumed else f"**[{t}]**" if i == consumed else t)
    line = "Tokens: " + " ".join(shown)
    if consumed >= n:
        return (f"{line}\n\n**All {n} tokens consumed**: no instruction left; the network is given `{token}` "
                "(straight on) until the destination.")
    return f"{line}\n\nCurrent token **{tokens[consumed]}** ({consumed + 1} of {n}); {consumed} consumed."


class RerunLogger:
    """Writes a replay to an ``.rrd`` file (see the module docs for what goes where).

    ``spec`` is the BEV's grid (for drawing paths on the BEV image); the map is voxel-downsampled to
    ``map_voxel_m`` and at most ``map_max_points`` points.
    """

    def __init__(self, path: str | Path, app_id: str = "kitti-lang", recording_id: str | None = None, *,
                 spec: BevSpec | None = None, ground_z: float = -KITTI_LIDAR_HEIGHT, map_voxel_m: float = 0.4,
                 map_max_points: int = 200_000, car_size_m: tuple[float, float] = (4.5, 1.8)):
        import rerun as rr

        self._rr = rr
        self.path = Path(path)
        self.spec = spec or BevSpec()
        self.ground_z = float(ground_z)
        self.map_voxel_m = float(map_voxel_m)
        self.map_max_points = int(map_max_points)
        self._closed = False
        self._step: int | None = None
        self._routes: dict[str, dict] = {}  # route id -> gt xy, waypoints, tokens, poses, passed
        self._current: str | None = None
        self._series: dict[str, list[str]] = {}  # metric group -> its series, in order of first appearance
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise VizError(f"{self.path.parent}: cannot create the recording's folder ({e})") from None
        # batch rows into large chunks: rerun's default batcher flushes every 200 ms, and a slow loop then writes
        # ~one chunk (with its schema) per log call, 2-3x the size of the same data compacted
        batching = rr.ChunkBatcherConfig(flush_tick=timedelta(seconds=60), flush_num_bytes=BATCH_BYTES)
        self.rec = rr.RecordingStream(app_id, recording_id=recording_id, batcher_config=batching)
        self.rec.set_log_time_enabled(False)  # only the step timeline: a replay has no wall-clock meaning
        self.rec.set_log_tick_enabled(False)
        try:
            self.rec.save(self.path, default_blueprint=self._blueprint())
        except Exception as e:  # rerun raises plain exceptions for unwritable paths
            raise VizError(f"{self.path}: cannot write the recording ({e})") from None
        log = self.rec.log
        log("/", rr.AnnotationContext(annotation_classes()), static=True)
        log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        length, width = car_size_m
        log("world/ego/car", rr.Boxes3D(centers=[[0.0, 0.0, self.ground_z + 0.75]],
                                        half_sizes=[[length / 2, width / 2, 0.75]], colors=[COLOURS["car"]]),
            static=True)

    @staticmethod
    def _blueprint(start: tuple[float, float, float] | None = None, ground_z: float = 0.0):
        """The layout; with ``start`` (the first route's start pose) the 3D camera begins 25 m behind and 30 m
        above the car, looking at it, and follows it."""
        import rerun.blueprint as rrb

        eye = rrb.EyeControls3D(tracking_entity="world/ego")
        if start is not None:
            x, y, yaw = start
            eye = rrb.EyeControls3D(position=[x - 25 * math.cos(yaw), y - 25 * math.sin(yaw), ground_z + 30],
                                    look_target=[x, y, ground_z], tracking_entity="world/ego")

        plots = rrb.Tabs(*[rrb.TimeSeriesView(origin=f"metrics/{g}", name=f"metrics: {g}") for g in METRIC_GROUPS],
                         active_tab=0, name="metrics")
        return rrb.Blueprint(
            rrb.Horizontal(
                rrb.Vertical(rrb.Spatial3DView(origin="world", name="world (camera follows the car)",
                                               background=rrb.BackgroundKind.GradientDark,
                                               eye_controls=eye),
                             plots, row_shares=[3, 2]),
                rrb.Vertical(rrb.Spatial2DView(origin="bev", name="BEV (network input)"),
                             rrb.TextDocumentView(origin="text/route", name="route"),
                             rrb.TextDocumentView(origin="text/pointer", name="token pointer"),
                             rrb.TextLogView(origin="events", name="events"),
                             rrb.TextDocumentView(origin="text/step", name="step record"),
                             row_shares=[4, 1.6, 1.3, 2.0, 2.0]),
                column_shares=[3, 2]),
            collapse_panels=True)

    # ---- static ------------------------------------------------------------------------------------------
    def log_map(self, points_world: np.ndarray, class_ids: np.ndarray) -> None:
        rr = self._rr
        pts = _check(points_world, (None, 3), "points_world", np.float32)
        ids = _check(class_ids, (len(pts),), "class_ids", np.int64)
        keep = voxel_downsample(pts, self.map_voxel_m, self.map_max_points)
        self.rec.log("world/map", rr.Points3D(pts[keep], class_ids=ids[keep].astype(np.uint16), radii=0.06),
                     static=True)

    def log_route(self, xy_world: np.ndarray, name: str = "gt", waypoints_xy: np.ndarray | None = None) -> None:
        """A route's ground truth (static): the polyline (M, 2) and its waypoints (K, 2). Drawn dimmed until
        the route begins; logging every route up front shows what is still to come."""
        rr = self._rr
        xy = _check(xy_world, (None, 2), "route xy_world")
        if not name or "/" in name:
            raise VizError(f"route name must be a non-empty word without '/', got {name!r}")
        wps = np.zeros((0, 2)) if waypoints_xy is None else _check(waypoints_xy, (None, 2), "route waypoints_xy")
        if name in self._routes:
            return
        self._routes[name] = {"gt": xy, "waypoints": wps, "tokens": [], "poses": [], "passed": -1, "begun": False}
        base = f"world/routes/{name}"
        self.rec.log(f"{base}/gt", rr.LineStrips3D([self._lift(xy, 0.05)], labels=[name]), static=True)
        if len(wps):
            self.rec.log(f"{base}/waypoints", rr.Points3D(self._lift(wps, 0.3), radii=0.8), static=True)
        if self._step is not None:
            self._style_routes()

    # ---- per route ---------------------------------------------------------------------------------------
    def begin_route(self, step: int, name: str, instruction: str, tokens: list[str],
                    gt_route_xy: np.ndarray | None = None, gt_waypoints_xy: np.ndarray | None = None) -> None:
        """Route ``name`` starts at global ``step``: highlight it, dim the others, show its instruction."""
        rr = self._rr
        if name not in self._routes:
            if gt_route_xy is None:
                raise VizError(f"route {name!r}: no ground truth logged (call log_route first or pass gt_route_xy)")
            self.log_route(gt_route_xy, name, gt_waypoints_xy)
        if not any(r["begun"] for r in self._routes.values()):  # the first route: put the camera behind the car
            gt = self._routes[name]["gt"]
            yaw = math.atan2(*(gt[min(5, len(gt) - 1)] - gt[0])[::-1]) if len(gt) > 1 else 0.0
            self.rec.send_blueprint(self._blueprint((float(gt[0, 0]), float(gt[0, 1]), yaw), self.ground_z))
        self._set_step(step)
        r = self._routes[name]
        r.update(tokens=list(tokens), instruction=instruction, begun=True, first_step=int(step))
        self._current = name
        self._style_routes()
        self._style_waypoints(name, 0)
        self.rec.log("text/route", rr.TextDocument(self._route_text(name), media_type="text/markdown"))
        self.rec.log("events", rr.TextLog(f"step {step}: route {name} begins: \"{instruction}\" -> tokens "
                                          f"{' '.join(tokens) or '(none)'}", level="INFO"))

    def end_route(self, step: int, name: str, success: bool, failure: str,
                  final_pose: tuple[float, float, float]) -> None:
        """The outcome of route ``name`` at global ``step`` (its last): a marker where it ended, the text."""
        rr = self._rr
        if name not in self._routes:
            raise VizError(f"route {name!r} ended but never began (call begin_route first)")
        self._set_step(step)
        r = self._routes[name]
        r.update(success=bool(success), failure=failure, last_step=int(step))
        x, y = float(final_pose[0]), float(final_pose[1])
        label = f"{name}: success" if success else f"{name}: {failure}"
        colour = COLOURS["success"] if success else COLOURS["failure"]
        self.rec.log(f"world/routes/{name}/outcome",
                     rr.Points3D(self._lift(np.array([[x, y]]), 1.5), radii=1.2, colors=[colour], labels=[label],
                                 show_labels=True))
        self.rec.log("text/route", rr.TextDocument(self._route_text(name), media_type="text/markdown"))
        where = f"at ({x:.1f}, {y:.1f})"
        self.rec.log("events", rr.TextLog(f"step {step}: route {name} " + ("succeeded" if success else f"failed: {failure}")
                                          + f" {where}", level="INFO" if success else "ERROR"))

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
        self._set_step(step)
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
        info = dict(info or {})
        route = self._routes.get(self._current) if self._current else None
        if route is not None:
            log("bev/gt", rr.LineStrips2D(self._gt_on_bev(route["gt"], x, y, yaw), radii=0.5, colors=[COLOURS["route"]]))
            consumed = int(info.get("tokens_consumed", 0))
            log("text/pointer", rr.TextDocument(pointer_text(route["tokens"], consumed, token), media_type="text/markdown"))
            passed = info.get("gt_waypoints_passed")
            if passed is not None:
                self._style_waypoints(self._current, int(passed))
        else:
            log("text/pointer", rr.TextDocument(f"Token: `{token}`" if token else "(no token)", media_type="text/markdown"))
        head = f"step {step}"
        if "route_step" in info and self._current:
            head += f" (route {self._current}, step {info['route_step']})"
        lines = [f"{head}: pose ({x:.2f} m, {y:.2f} m, {math.degrees(yaw):.1f} deg) in the world frame",
                 f"token: {token}"]
        for key, value in info.items():
            if key in ("step", "route_step", "token") or value is None or value == "":
                continue
            lines.append(f"{key}: {value}")
            group = metric_group(key)
            if (group is not None and isinstance(value, (bool, int, float, np.integer, np.floating))
                    and math.isfinite(float(value))):
                self._series_style(group, key)
                log(f"metrics/{group}/{key}", rr.Scalars(float(value)))
        log("text/step", rr.TextDocument("\n".join(lines)))
        if info.get("pointer_event"):
            log("events", rr.TextLog(f"step {step}: pointer: {info['pointer_event']}", level="INFO"))
        if info.get("plan_status") == "failed":
            log("events", rr.TextLog(f"step {step}: no plan ({info.get('plan_reason', '')})", level="WARN"))

    def _series_style(self, group: str, key: str) -> None:
        """Name and colour a metric's line once (static): each series of a view gets the next colour."""
        seen = self._series.setdefault(group, [])
        if key in seen:
            return
        seen.append(key)
        rgb = SERIES_COLOURS[(len(seen) - 1) % len(SERIES_COLOURS)]
        self.rec.log(f"metrics/{group}/{key}", self._rr.SeriesLines(colors=[rgb], names=[key]), static=True)

    def log_trajectory(self, xy_world: np.ndarray) -> None:
        """The current route's executed trajectory so far, at the last logged step (a route of its own,
        ``world/trajectory``, when no route has begun; static if no step was logged yet)."""
        rr = self._rr
        xy = _check(xy_world, (None, 2), "trajectory xy_world")
        entity = f"world/routes/{self._current}/trajectory" if self._current else "world/trajectory"
        strip = rr.LineStrips3D([self._lift(xy, 0.08)], radii=0.2, colors=[COLOURS["trajectory"]])
        self.rec.log(entity, strip, static=self._step is None)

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
    def _set_step(self, step: int) -> None:
        self._step = int(step)
        self.rec.set_time("step", sequence=self._step)

    def _style_routes(self) -> None:
        """Colours of every known route at the current step: the running one highlighted, the rest dimmed."""
        rr = self._rr
        for name, r in self._routes.items():
            on = name == self._current
            base = f"world/routes/{name}"
            self.rec.log(f"{base}/gt", rr.LineStrips3D.from_fields(
                colors=[COLOURS["route" if on else "route_dim"]], radii=[0.3 if on else 0.12]))
            if r["begun"] and not on:
                self.rec.log(f"{base}/trajectory", rr.LineStrips3D.from_fields(
                    colors=[COLOURS["trajectory_dim"]], radii=[0.12]))
            if len(r["waypoints"]) and not on:
                self.rec.log(f"{base}/waypoints", rr.Points3D.from_fields(colors=[COLOURS["route_dim"]]))

    def _style_waypoints(self, name: str, passed: int) -> None:
        rr = self._rr
        r = self._routes[name]
        if not len(r["waypoints"]) or passed == r["passed"]:
            return
        r["passed"] = passed
        colours = [COLOURS["waypoint_passed"] if i < passed else COLOURS["route"] for i in range(len(r["waypoints"]))]
        self.rec.log(f"world/routes/{name}/waypoints", rr.Points3D.from_fields(colors=colours))

    def _route_text(self, name: str) -> str:
        r = self._routes[name]
        tokens = " ".join(r["tokens"]) or "(none)"
        text = (f"**Route {name}** (from step {r.get('first_step')})\n\n> {r.get('instruction', '')}\n\n"
                f"NLE tokens: `{tokens}`; ground-truth waypoints: {len(r['waypoints'])}")
        if "last_step" in r:
            outcome = "**success**" if r["success"] else f"**failed: {r['failure']}**"
            text += f"\n\nOutcome at step {r['last_step']}: {outcome}"
        return text

    def _gt_on_bev(self, gt_xy: np.ndarray, x: float, y: float, yaw: float) -> list[np.ndarray]:
        """The parts of the ground-truth polyline inside the BEV, in BEV pixels (one strip per visible run)."""
        ego = world2ego_points_2d(gt_xy, x, y, yaw)
        px = self._pixels(ego)
        h, w = self.spec.shape
        inside = (px[:, 0] >= 0) & (px[:, 0] <= w) & (px[:, 1] >= 0) & (px[:, 1] <= h)
        strips, run = [], []
        for p, ok in zip(px, inside):
            if ok:
                run.append(p)
            elif run:
                strips.append(np.array(run))
                run = []
        if run:
            strips.append(np.array(run))
        return [s for s in strips if len(s) >= 2]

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
