"""``plan()``: an obstacle-free path from the ego to a local waypoint, on one BEV.

Pipeline: free space (``grid.free_space``) -> goal made reachable (projected when needed) -> OMPL
(``_ompl.solve``: the single steering curve if it is free, else RRT* with an iteration budget, then
deterministic shortcutting) -> dense check of the returned path against the inflated BEV grid -> result.

**Outcomes** (``PlanResult.status``):

- ``"exact"``: the path reaches the goal (within ``goal_tolerance_m``) and every point is on free cells.
- ``"fallback"``: no exact path; a *recorded* substitute, in this order of preference: the collision-free
  prefix of OMPL's best approximate path (the tree's closest approach to the goal), else a straight in-lane
  creep along the current heading up to ``creep_m``, cut before the first blocked cell. A fallback is returned
  only if it is at least ``min_fallback_m`` long. It is never a straight line through an obstacle.
- ``"failed"``: nothing safe to drive; ``path`` is the start pose alone.

**Goal**: a goal that is blocked, outside the BEV, or not connected to the start on the planning grid is
moved to the nearest connected free planning cell (recorded in ``notes``). Without ``goal_yaw`` the goal
heading is that of the circular arc leaving the ego tangentially through the goal (``2 * atan2(y, x)``),
clipped to +-90 deg: the natural heading of a constant-curvature approach.

**Determinism**: a result is a function of ``(bev, goal, goal_yaw, settings, spec, seed)`` alone (OMPL is
reseeded per call, the search stops after a fixed iteration count or at its first solution, the shortcutting
is deterministic), independent of earlier calls in the process. The one exception is the wall-time safety
cap, which is recorded in ``notes`` when it fires.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Literal

import numpy as np
from scipy import ndimage

from kitti_lang.bev.spec import BevSpec
from kitti_lang.planning import _ompl
from kitti_lang.planning.errors import PlanningError
from kitti_lang.planning.grid import FreeSpace, free_space
from kitti_lang.planning.path import first_blocked, path_length, reverse_length
from kitti_lang.planning.settings import PlannerSettings

Status = Literal["exact", "fallback", "failed"]


@dataclass(frozen=True)
class PlanResult:
    """One planning call. ``path`` is (M, 3) x, y, yaw (heading) in the ego frame, read-only, starting at
    (0, 0, 0); ``method`` is what produced it ("direct", "rrtstar", "informed-rrtstar", "approximate-prefix",
    "creep", "start", "none"); ``goal_xy``/``goal_yaw`` are the goal actually planned to."""

    path: np.ndarray
    status: Status
    reason: str
    length_m: float
    iterations: int
    ms: float
    method: str
    goal_xy: tuple[float, float]
    goal_yaw: float
    notes: tuple[str, ...] = ()
    seed: int = 0

    @property
    def ok(self) -> bool:
        return self.status != "failed"


def default_goal_yaw(goal_xy) -> float:
    """Heading at ``goal_xy`` of the arc that leaves (0, 0) along +x and passes through it, clipped to +-pi/2."""
    gx, gy = float(goal_xy[0]), float(goal_xy[1])
    if gx == 0.0 and gy == 0.0:
        return 0.0
    yaw = 2.0 * math.atan2(gy, gx)
    yaw = (yaw + math.pi) % (2 * math.pi) - math.pi
    return float(np.clip(yaw, -math.pi / 2, math.pi / 2))


def reachable_goal(free: FreeSpace, goal_xy: np.ndarray) -> tuple[np.ndarray, float] | None:
    """``(goal, 0.0)`` if the goal's planning cell is free and connected to the start, else the nearest such
    cell's centre and the distance moved; ``None`` when the start cannot move at all."""
    labels, _ = ndimage.label(free.coarse, structure=np.ones((3, 3), bool))
    sr, sc = free.xy_to_rowcol(np.zeros((1, 2)), coarse=True)
    start_label = labels[int(sr[0]), int(sc[0])]
    if start_label == 0:
        return None
    r, c = free.xy_to_rowcol(goal_xy[None], coarse=True)
    r, c = int(r[0]), int(c[0])
    if 0 <= r < labels.shape[0] and 0 <= c < labels.shape[1] and labels[r, c] == start_label:
        return np.asarray(goal_xy, np.float64), 0.0
    rr, cc = np.nonzero(labels == start_label)
    if len(rr) <= 1:
        return None
    centres = free.rowcol_to_xy(rr, cc, coarse=True)
    d = np.hypot(centres[:, 0] - goal_xy[0], centres[:, 1] - goal_xy[1])
    i = int(np.argmin(d))  # first minimum in row-major order: deterministic
    return centres[i], float(d[i])


def _check_goal(goal_xy_ego) -> np.ndarray:
    g = np.asarray(goal_xy_ego, dtype=np.float64).reshape(-1)
    if g.shape != (2,):
        raise PlanningError(f"Expected goal_xy_ego with shape (2,) (x ahead, y left, metres), got {np.shape(goal_xy_ego)}")
    if not np.isfinite(g).all():
        raise PlanningError(f"goal_xy_ego must be finite, got {g.tolist()}")
    return g


def plan(
    bev: np.ndarray,
    goal_xy_ego,
    goal_yaw: float | None = None,
    settings: PlannerSettings | None = None,
    spec: BevSpec | None = None,
    *,
    seed: int | None = None,
    free: FreeSpace | None = None,
) -> PlanResult:
    """Plan from the ego (0, 0, yaw 0) to ``goal_xy_ego`` on ``bev`` ((H, W) uint8 channel indices).

    ``spec``: the BEV's :class:`kitti_lang.bev.BevSpec` (default ``BevSpec()``: 128 x 128 at 0.25 m, ego at
    row 104, column 64); the BEV's shape must match it. ``seed`` overrides ``settings.seed`` for this call.
    ``free``: the BEV's :func:`free_space` for these settings when the caller already has it (the replay
    needs it for its controller too), so it is computed once per step.
    """
    t0 = time.perf_counter()
    settings = settings or PlannerSettings()
    seed = settings.seed if seed is None else int(seed)
    goal_in = _check_goal(goal_xy_ego)
    if goal_yaw is not None and not math.isfinite(float(goal_yaw)):
        raise PlanningError(f"goal_yaw must be finite or None, got {goal_yaw!r}")
    if free is None:
        free = free_space(bev, settings, spec)
    notes: list[str] = []
    if free.cleared_cells:
        notes.append(f"start: {free.cleared_cells} blocked cells under the car's footprint treated as free")

    def result(path, status, reason, method, iterations=0, goal=(0.0, 0.0), yaw=0.0):
        path = np.ascontiguousarray(path, dtype=np.float64)
        path.setflags(write=False)
        return PlanResult(path=path, status=status, reason=reason, length_m=path_length(path),
                          iterations=int(iterations), ms=1e3 * (time.perf_counter() - t0), method=method,
                          goal_xy=(float(goal[0]), float(goal[1])), goal_yaw=float(yaw), notes=tuple(notes),
                          seed=seed)

    start = np.zeros((1, 3))
    reach = reachable_goal(free, goal_in)
    if reach is None:
        return result(start, "failed", "the start is enclosed: no free planning cell is connected to it", "none")
    goal, moved = reach
    if moved > 0:
        notes.append(f"goal moved {moved:.2f} m from ({goal_in[0]:.2f}, {goal_in[1]:.2f}) to the nearest free "
                     f"cell connected to the start ({goal[0]:.2f}, {goal[1]:.2f})")
    yaw = default_goal_yaw(goal) if (goal_yaw is None or moved > 0) else float(goal_yaw)
    if goal_yaw is not None and moved > 0:
        notes.append(f"goal_yaw {goal_yaw:.3f} replaced by the arc heading {yaw:.3f} at the moved goal")
    if math.hypot(goal[0], goal[1]) <= settings.goal_tolerance_m:
        return result(start, "exact", "goal within goal_tolerance_m of the start", "start", 0, goal, yaw)

    if settings.preferred_clearance_m is not None and settings.preferred_clearance_m > settings.inflation_radius_m:
        wide = _preferred(free, goal, settings, seed)
        if wide is not None:
            states, pgoal, pyaw, method, iterations, moved_by = wide
            if moved_by > 0:
                notes.append(f"preferred clearance {settings.preferred_clearance_m:g} m: goal moved {moved_by:.2f} m")
            notes.append(f"kept {settings.preferred_clearance_m:g} m from non-drivable cells")
            reason = "single steering curve is collision-free" if method == "direct" else \
                f"exact solution after {iterations} iterations"
            return result(states, "exact", reason + f" with {settings.preferred_clearance_m:g} m clearance", method,
                          iterations, pgoal, pyaw)
    return _plan_ompl(free, goal, yaw, settings, seed, notes, result)


def _plan_ompl(free: FreeSpace, goal: np.ndarray, yaw: float, settings: PlannerSettings, seed: int, notes: list[str],
               result) -> PlanResult:
    """RRT* to (goal, yaw); else the free prefix of its path, else a straight creep in the lane, else failed.
    ``result(path, status, reason, method, iterations, goal, yaw)`` makes the :class:`PlanResult`."""
    start = np.zeros((1, 3))
    out = _ompl.solve(free, (goal[0], goal[1], yaw), settings, seed)
    notes.extend(out.notes)
    if out.states is not None:
        n_ok = first_blocked(free.is_free(out.states[:, :2]))
        if out.exact and n_ok == len(out.states):
            reason = "single steering curve is collision-free" if out.method == "direct" else \
                f"exact solution after {out.iterations} iterations"
            return result(out.states, "exact", reason, out.method, out.iterations, goal, yaw)
        prefix = out.states[:n_ok]
        if len(prefix) >= 2 and path_length(prefix) >= settings.min_fallback_m:
            if out.exact:
                why = (f"the exact path crosses an inflated cell after {path_length(prefix):.2f} m "
                       "(edge check clipped a corner); kept its free prefix")
            else:
                why = (f"no exact solution in {out.iterations} iterations ({settings.restarts} attempts); kept the "
                       f"free prefix of the closest approximate path (ends {out.goal_gap_m:.2f} from the goal)")
            return result(prefix, "fallback", why, "approximate-prefix", out.iterations, goal, yaw)
    creep = _creep(free, settings)
    no_exact = f"no exact solution in {out.iterations} iterations ({settings.restarts} attempts)"
    if creep is not None:
        return result(creep, "fallback", f"{no_exact} and no usable approximate path; straight in-lane creep of "
                      f"{path_length(creep):.2f} m", "creep", out.iterations, goal, yaw)
    return result(start, "failed", f"{no_exact}, no approximate path and no free creep of "
                  f"{settings.min_fallback_m:g} m ahead", "none", out.iterations, goal, yaw)


def _preferred(free: FreeSpace, goal: np.ndarray, s: PlannerSettings, seed: int):
    """An exact path in the free space with the preferred clearance, or ``None``: (states, goal, yaw, method,
    iterations, goal shift). Its goal is the (reachable) goal, moved at most ``preferred_goal_shift_m``."""
    wide = free.with_clearance(s.preferred_clearance_m)
    if wide is None:
        return None
    reach = reachable_goal(wide, goal)
    if reach is None or reach[1] > s.preferred_goal_shift_m:
        return None
    g, moved = reach
    if math.hypot(g[0], g[1]) <= s.goal_tolerance_m:
        return None
    yaw = default_goal_yaw(g)
    tier = s.model_copy(update={"restarts": max(1, s.preferred_restarts), "preferred_clearance_m": None})
    if s.preferred_restarts == 0:
        tier = tier.model_copy(update={"max_iterations": 1})
    out = _ompl.solve(wide, (g[0], g[1], yaw), tier, seed)
    if out.states is None or not out.exact or (s.preferred_restarts == 0 and out.method != "direct"):
        return None
    if first_blocked(free.is_free(out.states[:, :2])) != len(out.states):
        return None
    # a roomier path is worth it only as a forward drive not much longer than the way there (RRT* in a
    # narrow corridor of the wide space can return back-and-forth manoeuvres)
    if reverse_length(out.states) > 0.05 or path_length(out.states) > s.preferred_max_detour * math.hypot(g[0], g[1]) + 1.0:
        return None
    return out.states, g, yaw, out.method, out.iterations, moved


def _creep(free: FreeSpace, s: PlannerSettings) -> np.ndarray | None:
    n = int(math.floor(s.creep_m / s.path_step_m)) + 1
    xs = np.arange(n) * s.path_step_m
    pts = np.stack([xs, np.zeros(n), np.zeros(n)], axis=1)
    k = first_blocked(free.is_free(pts[:, :2]))
    if k < 2 or xs[k - 1] < s.min_fallback_m:
        return None
    return pts[:k]
