"""The OMPL part of the planner: the only module in kitti-lang that imports ``ompl``.

Every OMPL object lives inside :func:`solve` (module-level OMPL objects make nanobind report leaks at exit).

**Seeding (OMPL 2.0.1, verified).** Each OMPL ``RNG`` (one per sampler, planner, nearest-neighbour structure,
path simplifier) draws its seed from one process-global seed generator when it is constructed.
``ou.RNG.setSeed(s)`` called after RNGs exist logs "Random number generation already started. Changing seed
now will not lead to deterministic sampling." but still **re-seeds that generator**, so every RNG created
afterwards gets the same seed sequence. :func:`solve` therefore calls ``setSeed`` (logging muted) before it
builds anything and again before each RRT* attempt (seed :func:`attempt_seed`), and builds its objects in a
fixed order: a solve depends only on its inputs and seed, not on what ran earlier in the process (tested
in-process and across subprocesses), so episodes can run in any process and any order. Seed 0 is special in
OMPL (ignored once RNGs exist, so silently non-deterministic): :func:`ompl_seed` maps every seed to
1..2**31-1. The generator is process-global: two threads planning at once would interleave their seeds, so
parallelise with processes (a Python validity callback holds the GIL anyway).

**Search.** (1) The single steering curve to the goal (Reeds-Shepp/Dubins optimal when collision-free).
(2) Else up to ``restarts`` RRT* attempts of ``max_iterations`` each (stopping at the first exact solution by
default); an approximate result is repaired by one steering curve from its path to a goal state when one is
free. (3) Deterministic shortcutting (:func:`_shortcut`). Goal headings: :func:`goal_yaws`. Collision
checks: a Python callback on the coarse grid as a flat Python list (Reeds-Shepp/Dubins, with OMPL's own
curve motion validators), or a numpy straight-edge ``MotionValidator`` (SE(2)).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from kitti_lang.planning.grid import FreeSpace
from kitti_lang.planning.settings import PlannerSettings


def ompl_seed(seed: int) -> int:
    """A seed OMPL accepts at any time (never 0)."""
    return int(seed) % (2**31 - 1) + 1


def _set_seed_quietly(ou, seed: int) -> None:
    previous = ou.getLogLevel()
    ou.setLogLevel(ou.LOG_NONE)
    try:
        ou.RNG.setSeed(ompl_seed(seed))
    finally:
        ou.setLogLevel(previous)


def init_process(seed: int = 1, log_level: str = "error") -> None:
    """Worker initialiser: seed OMPL's generator once and set its log level ("none", "error", "warn", "info").

    Not required for reproducibility (every ``plan()`` call reseeds), but keeps worker logs quiet.
    """
    from ompl import util as ou

    levels = {"none": ou.LOG_NONE, "error": ou.LOG_ERROR, "warn": ou.LOG_WARN, "info": ou.LOG_INFO}
    _set_seed_quietly(ou, seed)
    ou.setLogLevel(levels[log_level])


@dataclass
class Outcome:
    """What :func:`solve` found: dense path states (K, 3) (yaw = heading), or ``None``."""

    states: np.ndarray | None
    exact: bool
    method: str  # "direct" | "rrtstar" | "informed-rrtstar" | "none"
    iterations: int
    goal_gap_m: float  # distance of the path's end to the goal state (state-space metric); inf without a path
    notes: list[str] = field(default_factory=list)


def solve(free: FreeSpace, goal: tuple[float, float, float], settings: PlannerSettings, seed: int) -> Outcome:
    """Plan from the ego (0, 0, 0) to ``goal`` on ``free.coarse``; see :func:`kitti_lang.planning.plan`."""
    from ompl import base as ob, geometric as og, util as ou

    previous_level = ou.getLogLevel()
    _set_seed_quietly(ou, seed)  # before any OMPL object exists in this call
    ou.setLogLevel(ou.LOG_ERROR)  # RRT* info lines and the Dubins symmetry warning; outcomes are recorded instead
    try:
        return _solve(ob, og, ou, free, goal, settings, seed)
    finally:
        ou.setLogLevel(previous_level)


def _solve(ob, og, ou, free: FreeSpace, goal_pose, s: PlannerSettings, seed: int) -> Outcome:
    si, space, is_valid, keep = _space_information(ob, free, s)  # noqa: F841 - keep: alive while OMPL runs
    start = space.allocState()
    start.setXY(0.0, 0.0)
    start.setYaw(0.0)
    goals = []
    for yaw in goal_yaws(goal_pose[2], s):
        st = space.allocState()
        st.setXY(float(goal_pose[0]), float(goal_pose[1]))
        st.setYaw(float(yaw))
        goals.append(st)
    if s.try_direct and is_valid(goals[0]):
        for st in goals:  # nominal heading first, then alternately further off it: deterministic
            if si.checkMotion(start, st):
                path = og.PathGeometric(si, start, st)
                return Outcome(_dense(si, path, s), True, "direct", 0, 0.0, [])
    return _search(ob, og, ou, si, space, start, goals, s, seed)


def _space_information(ob, free: FreeSpace, s: PlannerSettings):
    """OMPL's space information on the free-space grid: (si, state space, the validity test, python objects the
    C++ side holds and that must outlive the search)."""
    k = free.factor
    hp, wp = free.coarse.shape
    flat = free.coarse.ravel().tolist()  # python list lookups beat numpy scalar indexing in callbacks
    # BevSpec's own affine map at the ego pose: row_f = o[0] + M[0, 0] * x, col_f = o[1] + M[1, 1] * y
    M, o = free.spec.world_to_rowcol_affine(0.0, 0.0, 0.0)
    a, b = float(o[0]) / k, float(o[1]) / k
    ax, by = float(M[0, 0]) / k, float(M[1, 1]) / k

    def is_valid(st) -> bool:
        u = a + st.getX() * ax
        v = b + st.getY() * by
        if u < 0.0 or v < 0.0 or u >= hp or v >= wp:
            return False
        return flat[int(u) * wp + int(v)]

    if s.state_space == "reeds-shepp":
        space = ob.ReedsSheppStateSpace(s.turning_radius_m)
    elif s.state_space == "dubins":
        space = ob.DubinsStateSpace(s.turning_radius_m)
    else:
        space = ob.SE2StateSpace()
    x0, x1, y0, y1 = free.spec.extent()
    bounds = ob.RealVectorBounds(2)
    bounds.low = [x0, y0]
    bounds.high = [x1, y1]
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(is_valid)
    si.setStateValidityCheckingResolution(s.step_m / si.getMaximumExtent())
    keep = [is_valid]
    if s.state_space == "se2":
        mv = _grid_motion_validator(ob, si, free.coarse, a, b, ax, by, s.step_m)
        si.setMotionValidator(mv)
        keep.append(mv)
    si.setup()
    return si, space, is_valid, keep


def _search(ob, og, ou, si, space, start, goals, s: PlannerSettings, seed: int) -> Outcome:
    """RRT* restarts until an exact solution (an approximate one joined to the goal counts), else the closest."""
    notes: list[str] = []
    deadline = time.perf_counter() + 1e-3 * s.max_wall_ms
    total = 0
    best = None  # (gap, path) of the closest approximate solution over the attempts
    for attempt in range(s.restarts):
        # each attempt is a fresh tree with its own derived seed: RRT*'s time-to-solution is heavy-tailed,
        # so a few short searches beat one long one
        _set_seed_quietly(ou, attempt_seed(seed, attempt))
        status, path, goal, iterations, capped = _rrtstar(ob, og, si, space, start, goals, s, deadline)
        total += iterations
        if capped:
            notes.append(f"wall-time cap {s.max_wall_ms:g} ms hit in attempt {attempt + 1} after {total} "
                         "iterations: this result is not reproducible; raise max_wall_ms or lower max_iterations")
        if path is None:
            notes.append(f"attempt {attempt + 1}: OMPL {status}")
        else:
            exact = status == "exact"
            gap = 0.0 if exact else float(goal.distanceGoal(path.getState(path.getStateCount() - 1)))
            if not exact and s.repair_approximate:
                joined = _connect_to_goal(og, si, path, goals, s.shortcut_spacing_m)
                if joined is not None:
                    path, exact, gap = joined, True, 0.0
                    notes.append(f"attempt {attempt + 1}: RRT* ended approximate; joined its path to the goal "
                                 "with one steering curve")
            if exact:
                if attempt:
                    notes.append(f"exact solution in attempt {attempt + 1} of {s.restarts}")
                path = _shortcut(og, si, path, s.shortcut_spacing_m)
                return Outcome(_dense(si, path, s), True, s.planner, total, 0.0, notes)
            if best is None or gap < best[0]:
                best = (gap, path)
        if capped:
            break
    if best is None:
        return Outcome(None, False, s.planner, total, math.inf, notes)
    path = _shortcut(og, si, best[1], s.shortcut_spacing_m)
    return Outcome(_dense(si, path, s), False, s.planner, total, best[0], notes)


def attempt_seed(seed: int, attempt: int) -> int:
    """The seed of restart ``attempt`` (0: ``seed`` itself)."""
    return int(seed) + 1_000_003 * int(attempt)


def _rrtstar(ob, og, si, space, start, goals, s: PlannerSettings, deadline: float):
    """One RRT* search of at most ``s.max_iterations``: (status, path | None, goal, iterations, capped)."""
    pdef = ob.ProblemDefinition(si)
    pdef.addStartState(start)
    goal = ob.GoalStates(si)
    for st in goals:
        goal.addState(st)
    goal.setThreshold(s.goal_tolerance_m)
    pdef.setGoal(goal)
    objective = ob.PathLengthOptimizationObjective(si)
    if s.stop == "first-solution":  # RRT* stops as soon as its cost satisfies the threshold
        objective.setCostThreshold(ob.Cost(math.inf))
    elif s.stop == "cost":
        nearest = min(float(space.distance(start, st)) for st in goals)
        objective.setCostThreshold(ob.Cost(s.stop_cost_factor * nearest))
    pdef.setOptimizationObjective(objective)
    planner = og.InformedRRTstar(si) if s.planner == "informed-rrtstar" else og.RRTstar(si)
    planner.setRange(s.range_m)
    planner.setGoalBias(s.goal_bias)
    planner.setRewireFactor(s.rewire_factor)
    planner.setProblemDefinition(pdef)
    planner.setup()
    budget = s.max_iterations
    capped = [False]

    def stop() -> bool:
        if planner.numIterations() >= budget:
            return True
        if time.perf_counter() > deadline:
            capped[0] = True
            return True
        return False

    status = planner.solve(ob.PlannerTerminationCondition(stop))
    iterations = int(planner.numIterations())
    if status == ob.PlannerStatus.EXACT_SOLUTION:
        kind = "exact"
    elif status == ob.PlannerStatus.APPROXIMATE_SOLUTION:
        kind = "approximate"
    else:
        return status.asString(), None, goal, iterations, capped[0]
    path = og.PathGeometric(pdef.getSolutionPath())  # a copy: pdef and planner die with this frame
    return kind, path, goal, iterations, capped[0]


def goal_yaws(yaw: float, s: PlannerSettings) -> list[float]:
    """The goal headings tried, nominal first: ``yaw`` and ``goal_yaw_samples - 1`` more spread evenly over
    +-``goal_yaw_tolerance_deg``, ordered by distance from ``yaw`` (left before right on ties)."""
    n = s.goal_yaw_samples
    tol = math.radians(s.goal_yaw_tolerance_deg)
    if n <= 1 or tol == 0.0:
        return [yaw]
    offsets = np.linspace(-tol, tol, n if n % 2 else n + 1)
    offsets = sorted(offsets, key=lambda o: (abs(o), -o))[:n]
    return [float(yaw + o) for o in offsets]


def _connect_to_goal(og, si, path, goals, spacing_m: float):
    """Repair an approximate solution: walking back from its end (states about ``spacing_m`` apart), the first
    state with a collision-free steering curve to one of the goal states gets it appended. ``None`` if none."""
    dense = og.PathGeometric(path)
    n = int(float(dense.length()) / spacing_m) + 1
    if n > dense.getStateCount():
        dense.interpolate(n)
    states = list(dense.getStates())
    for i in range(len(states) - 1, -1, -1):
        for g in goals:
            if si.checkMotion(states[i], g):
                return og.PathGeometric(si, states[:i + 1] + [g])
    return None


def _shortcut(og, si, path, spacing_m: float):
    """Deterministic shortcutting (OMPL's PathSimplifier draws random shortcuts; this is a function of the
    path alone). Three greedy farthest-reachable passes, each kept only if it shortens the path: over the
    path's vertices; over the path subdivided to about ``spacing_m``; and over that subdivision with every
    inner state's yaw replaced by the direction of travel, which removes Reeds-Shepp detours driven
    backwards or facing the wrong way (RRT* samples random headings)."""
    best = _greedy(og, si, path)
    if best is None:  # a joined (repaired) path whose dense states do not all connect pairwise: keep it as is
        best = path
    n = int(float(best.length()) / spacing_m) + 1
    if n <= best.getStateCount():
        return best
    dense = og.PathGeometric(best)
    dense.interpolate(n)
    for candidate in (_greedy(og, si, dense), _greedy(og, si, _forward_headings(og, si, dense))):
        if candidate is not None and float(candidate.length()) < float(best.length()) - 1e-9:
            best = candidate
    return best


def _forward_headings(og, si, path):
    """A copy of ``path`` whose inner states face along the xy polyline (first and last state unchanged)."""
    states = [si.cloneState(st) for st in path.getStates()]
    xy = np.array([[st.getX(), st.getY()] for st in states])
    d = np.diff(xy, axis=0)
    for i in range(1, len(states) - 1):
        v = d[i - 1] + d[i]  # central difference
        if v[0] * v[0] + v[1] * v[1] > 1e-12:
            states[i].setYaw(math.atan2(v[1], v[0]))
    return og.PathGeometric(si, states)


def _greedy(og, si, path):
    """From each kept state jump to the farthest later state with a valid motion; ``None`` if some state
    cannot even reach its successor (possible after re-heading)."""
    states = list(path.getStates())
    n = len(states)
    if n <= 2:
        return path
    keep = [0]
    i = 0
    while i < n - 1:
        j = n - 1
        while j > i + 1 and not si.checkMotion(states[i], states[j]):
            j -= 1
        if j == i + 1 and not si.checkMotion(states[i], states[j]):
            return None
        keep.append(j)
        i = j
    return og.PathGeometric(si, [states[i] for i in keep])


def _dense(si, path, s: PlannerSettings) -> np.ndarray:
    """Interpolate the path (following the curves of car-like spaces) to about ``path_step_m`` spacing."""
    length = float(path.length())
    segments = path.getStateCount() - 1
    # OMPL shares ``count`` among the segments by length, rounding down: one spare point per segment
    n = max(2, int(math.ceil(length / s.path_step_m)) + 1 + segments)
    if segments >= 1:
        path.interpolate(n)
    out = np.array([[st.getX(), st.getY(), st.getYaw()] for st in path.getStates()], dtype=np.float64)
    if s.state_space == "se2":  # SE(2) blends yaw linearly: use the direction of travel instead
        out[:, 2] = _travel_heading(out[:, :2], out[0, 2])
    return out


def _travel_heading(xy: np.ndarray, yaw0: float) -> np.ndarray:
    d = np.diff(xy, axis=0)
    seg = np.arctan2(d[:, 1], d[:, 0])
    moving = np.hypot(d[:, 0], d[:, 1]) > 1e-9
    yaw = np.empty(len(xy))
    last = yaw0
    for i in range(len(d)):
        if moving[i]:
            last = seg[i]
        yaw[i + 1] = last
    yaw[0] = seg[np.flatnonzero(moving)[0]] if moving.any() else yaw0
    return yaw


def _grid_motion_validator(ob, si, coarse: np.ndarray, a: float, b: float, ax: float, by: float, step: float):
    """Straight-edge motion check with numpy (SE(2) only: its motions are straight lines in xy)."""
    hp, wp = coarse.shape

    class GridMotionValidator(ob.MotionValidator):
        def checkMotion(self, s1, s2, *rest):
            xa, ya, xb, yb = s1.getX(), s1.getY(), s2.getX(), s2.getY()
            t = np.linspace(0.0, 1.0, max(2, int(math.hypot(xb - xa, yb - ya) / step) + 2))
            u = a + (xa + (xb - xa) * t) * ax
            v = b + (ya + (yb - ya) * t) * by
            if u.min() < 0 or v.min() < 0 or u.max() >= hp or v.max() >= wp:
                return False
            return bool(coarse[u.astype(np.intp), v.astype(np.intp)].all())

    return GridMotionValidator(si)
