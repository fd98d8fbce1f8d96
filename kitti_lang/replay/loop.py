"""The closed loop of the paper, one route at a time.

Per step: query the map database at the virtual pose -> 9-channel BEV -> the waypoint network predicts a
local waypoint for the current token -> OMPL RRT* plans to it on the BEV -> the pose advances
``step_m`` along the plan -> the token pointer sees the new pose and the scene -> repeat.

Two steps stand between the network's waypoint and the planner's goal: on the approach to a turn the car
holds its lane (``hold_m``), and once the perceived junction centre is within ``commit_m`` the waypoint of that
step is kept in the world and followed through the junction (``commit_steps``, ``commit_min_ahead_m``): under
the car the scene head loses the junction and the waypoint can flip to another branch.

The loop sees only the map database (scans + labels + poses) and the instruction's tokens. The ground
truth (route polyline and waypoints from the annotation) is read only by the judge
(:mod:`kitti_lang.replay.judge`), to end an episode: success when every ground-truth waypoint has been
passed in order (the last one is the destination); failures ``wrong turn`` (further than ``off_route_m``
from the ground-truth route), ``no plan`` (the planner failed ``max_plan_failures`` steps in a row),
``stuck`` (no progress for ``stuck_steps`` steps) and ``step limit``.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from kitti_lang.frames import world2ego_points_2d
from kitti_lang.language.tokens import strip_signal
from kitti_lang.planning import PlannerSettings, advance_along, free_space, plan
from kitti_lang.replay.judge import Judge
from kitti_lang.replay.pointer import Perception, PointerSettings, TokenPointer

FINAL_TOKEN = "NL"  # after the last token: keep going straight to the destination


class ReplaySettings(BaseModel):
    model_config = ConfigDict(extra="forbid")

    step_m: float = Field(2.0, gt=0, description="arc length executed per step (m)")
    waypoint_radius_m: float = Field(6.0, gt=0, description="a ground-truth waypoint counts as passed within this distance")
    off_route_m: float = Field(8.0, gt=0, description="further than this from the ground-truth route is a wrong turn")
    lookahead_m: float = Field(6.0, gt=0, description="pure-pursuit look-ahead along the planned path (the low-level controller)")
    stuck_steps: int = Field(6, ge=1)
    max_plan_failures: int = Field(3, ge=1)
    step_budget_factor: float = Field(2.0, gt=1, description="step limit = factor x route length / step_m + 20")
    hold_m: float | None = Field(7.0, description="turn tokens: hold the lane until the perceived junction centre is "
                                 "this close, then plan to the waypoint (None: always plan to the waypoint). 7 m: "
                                 "chosen by select-replay on the validation worlds under both profiles (10 m before: a "
                                 "left turn planned from 13 m before the centre cut across a wide road's oncoming lanes)")
    min_hold_m: float = Field(3.0, gt=0, description="shortest lane-holding segment worth planning")
    commit_m: float | None = Field(8.0, description="inside a junction the network's waypoint is unstable (the scene "
                                   "head loses the junction under the car): once the perceived junction centre is this "
                                   "close, the waypoint of that step is kept (in the world) and followed through the "
                                   "junction (None: never)")
    commit_steps: int = Field(6, ge=1, description="... for at most this many steps")
    commit_min_ahead_m: float = Field(6.0, gt=0, description="... while the kept waypoint is still this far ahead")
    seed: int = 0
    planner: PlannerSettings = Field(default_factory=lambda: PlannerSettings(preferred_clearance_m=3.0))
    pointer: PointerSettings = Field(default_factory=PointerSettings)


@dataclass(frozen=True)
class RouteTask:
    """What one episode needs: the instruction's tokens, a start pose, and (for the judge only) the ground truth."""

    route_id: str
    instruction: str
    tokens: list[str]
    start: tuple[float, float, float]  # world x, y, yaw
    gt_route_xy: np.ndarray  # (M, 2) world polyline of the reference drive
    gt_waypoints_xy: np.ndarray  # (K, 2), the last is the destination
    gt_tokens: list[str | None]


@dataclass
class EpisodeResult:
    route_id: str
    instruction: str
    tokens: list[str]
    success: bool
    failure: str
    steps: int
    distance_m: float
    waypoints_passed: int
    waypoints_total: int
    tokens_consumed: int
    trajectory: np.ndarray  # (S+1, 3) world x, y, yaw
    gt_tokens: list[str] = field(default_factory=list)  # the annotation's encoding (tokens are the NLE's)
    records: list[dict] = field(default_factory=list)
    pointer_events: list[dict] = field(default_factory=list)

    def row(self) -> dict:
        return {"route": self.route_id, "instruction": self.instruction, "tokens": " ".join(self.tokens),
                "gt_tokens": " ".join(self.gt_tokens),
                "success": self.success, "failure": self.failure, "steps": self.steps,
                "distance_m": round(self.distance_m, 1), "waypoints": f"{self.waypoints_passed}/{self.waypoints_total}",
                "tokens_consumed": f"{self.tokens_consumed}/{len(self.tokens)}"}


def _perception(scene) -> Perception:
    """The waypoint network's scene head (:class:`kitti_lang.waypoint.SceneInfo`) as the pointer reads it."""
    return Perception(junction=float(scene.junction_ahead), junction_dist_m=float(scene.junction_dist_m),
                      left=float(scene.left), straight=float(scene.straight), right=float(scene.right),
                      light=float(scene.traffic_light))


ALTERNATIVES = ("L", "NL", "R", "NR")


def _with_choices(seen: Perception, alts: dict, min_wp_m: float = 0.0) -> tuple[Perception, tuple[float, float]]:
    """``seen`` with the choice on each side: how far the network's waypoint for turning left (right) lies from
    the farthest of its waypoints for the other tokens, on this BEV. Only waypoints at least ``min_wp_m`` from
    the ego count (nearer, the network shows no road for that token: 0 m when the turn's own waypoint is one)."""
    real = {t: float(np.linalg.norm(alts[t])) >= min_wp_m for t in ALTERNATIVES}

    def spread(t):
        if not real[t]:
            return 0.0
        return max((float(np.linalg.norm(alts[t] - alts[o])) for o in ALTERNATIVES if o != t and real[o]), default=0.0)

    left, right = spread("L"), spread("R")
    wps = tuple((float(alts[t][0]), float(alts[t][1])) for t in ALTERNATIVES)
    return dataclasses.replace(seen, left_choice_m=left, right_choice_m=right, branch_wps=wps), (left, right)


def _alternatives(predictor, net_in) -> dict:
    """The network's waypoint for each of L, NL, R, NR on one BEV (the map encoded once)."""
    return {t: np.asarray(p.waypoint_ego, np.float64) for t, p in zip(ALTERNATIVES, predictor.predict_tokens(net_in, list(ALTERNATIVES)))}


def _holding(pred, token: str, s: "ReplaySettings") -> bool:
    sc = pred.scene
    return (strip_signal(token) in ("L", "R") and s.hold_m is not None and sc.junction_ahead >= s.pointer.junction_prob
            and float(sc.junction_dist_m) - s.hold_m >= s.min_hold_m)


def _approach_goal(predictor, net_in, pred, token: str, s: "ReplaySettings", alts: dict | None = None) -> tuple[np.ndarray, bool]:
    """Where to plan to this step: the network's waypoint, except on the approach to a turn. A turn token's
    waypoint lies on the branch, and a path straight to it from far before the junction cuts the corner through
    the oncoming lane. While the scene head sees the junction centre more than ``hold_m`` ahead, the car holds
    its lane: it plans to the point ``junction distance - hold_m`` along the network's waypoint for passing
    that side (NL / NR: the lane through the junction), then turns toward the waypoint from there. Where the
    scene head sees no road straight on (a T junction met from its stem) there is no lane through the
    junction: the waypoint for passing points at one of the branches, and holding toward it would steer the
    car into the other side's turn; the car holds its heading instead."""
    wp = np.asarray(pred.waypoint_ego, np.float64)
    if not _holding(pred, token, s):
        return wp, False
    ahead = float(pred.scene.junction_dist_m) - s.hold_m
    if float(pred.scene.straight) < s.pointer.branch_prob:
        return np.array([ahead, 0.0]), True
    passing = "N" + strip_signal(token)
    w = alts[passing] if alts is not None else np.asarray(predictor.predict(net_in, passing).waypoint_ego, np.float64)
    n = float(np.linalg.norm(w))
    if n < 1e-6:
        return wp, False
    return w * (min(ahead, n) / n), True


def pure_pursuit(path: np.ndarray, step_m: float, lookahead_m: float, free=None) -> tuple[float, float, float]:
    """The low-level controller: drive ``step_m`` along the circular arc through the ego and the point
    ``lookahead_m`` along the planned path (pure pursuit). It turns in where a shortest path would go
    straight to the last moment and then turn at the minimum radius. Returns the ego-frame (dx, dy, dyaw).
    Falls back to the path itself when the look-ahead point lies behind the car (a reversing plan) or the
    arc leaves the planner's free space."""
    p = np.asarray(path)[:, :2]
    seg = np.linalg.norm(np.diff(p, axis=0), axis=1)
    s = np.r_[0.0, np.cumsum(seg)]
    if s[-1] < 1e-6:
        return 0.0, 0.0, 0.0
    la = min(lookahead_m, s[-1])
    gx, gy = np.interp(la, s, p[:, 0]), np.interp(la, s, p[:, 1])
    d2 = gx * gx + gy * gy
    step = min(step_m, s[-1])
    if gx <= 0.1 or d2 < 1e-6:
        return advance_along(path, step)
    k = 2.0 * gy / d2  # curvature of the arc through (0, 0) tangent to x, and (gx, gy)
    if abs(k) < 1e-9:
        out = (step, 0.0, 0.0)
    else:
        th = k * step
        out = (math.sin(th) / k, (1.0 - math.cos(th)) / k, th)
    if free is not None:
        t = np.linspace(0.0, 1.0, 8)[1:]
        if abs(k) < 1e-9:
            pts = np.stack([t * step, 0 * t], 1)
        else:
            th = k * step * t
            pts = np.stack([np.sin(th) / k, (1 - np.cos(th)) / k], 1)
        if not free.is_free(pts).all():
            return advance_along(path, step)
    return out


def _ego2world(x, y, yaw, dx, dy, dyaw):
    c, s = math.cos(yaw), math.sin(yaw)
    return x + c * dx - s * dy, y + s * dx + c * dy, (yaw + dyaw + math.pi) % (2 * math.pi) - math.pi


@dataclass
class Commitment:
    """The waypoint kept in the world through a junction: for ``token``, at world (x, y), kept ``steps`` steps."""

    token: str
    x: float
    y: float
    steps: int = 0


@dataclass
class EpisodeState:
    """What the loop carries from one step to the next (the judge keeps its own)."""

    x: float
    y: float
    yaw: float
    trajectory: list = field(default_factory=list)  # (x, y, yaw) after every move, the start first
    distance_m: float = 0.0
    plan_failures: int = 0  # failed plans in a row
    failure: str = "step limit"
    records: list = field(default_factory=list)
    committed: Commitment | None = None
    armed: bool = True  # a new commitment needs the junction out of commit range first

    @property
    def pose(self) -> tuple[float, float, float]:
        return self.x, self.y, self.yaw


@dataclass(frozen=True)
class Decision:
    """Where the car plans to this step and why: the token, the network's prediction for it, the goal (ego
    frame), whether the car holds its lane, the committed point, the choice distances and the pointer event."""

    token: str
    pred: object
    goal: np.ndarray
    held: bool
    commit: np.ndarray | None
    choice: tuple[float, float] | None
    event: object


PLANNER_SEED_STRIDE = 100_003  # a prime above any episode's step count: no two (seed, step) pairs share a seed


def planner_seed(seed: int, step: int) -> int:
    """The RRT* seed of one step: fixed by the replay seed and the step, so a replay repeats exactly."""
    return seed * PLANNER_SEED_STRIDE + step


def _perceive(db, predictor, st: EpisodeState) -> tuple[np.ndarray, np.ndarray]:
    """The map database at the pose: the semantic BEV (the planner's) and the network's input (the same BEV,
    or the occupancy BEV for a network without semantics)."""
    spec = predictor.spec
    bev = db.bev(st.x, st.y, st.yaw, spec)
    net_in = db.occupancy(st.x, st.y, st.yaw, spec) if predictor.input_kind != "semantic" else bev
    return bev, net_in


def _choose_goal(predictor, pointer: TokenPointer, net_in, st: EpisodeState, step: int, s: ReplaySettings) -> Decision:
    """The pointer sees where the car is and what the scene head says here (a consumed token means the waypoint
    is predicted again for the next one: rare, once per junction); then the goal of this step: the network's
    waypoint, held in the lane on the approach to a turn, or the point committed to through a junction."""
    token = pointer.current or FINAL_TOKEN
    pred = predictor.predict(net_in, token)
    seen = _perception(pred.scene)
    choice = alts = None
    wants_choice = pointer.wants_choice(seen)
    if wants_choice or _holding(pred, token, s):
        alts = _alternatives(predictor, net_in)
    if wants_choice:
        # is there a choice to make here? the network's waypoints for turning and for the other tokens
        seen, choice = _with_choices(seen, alts, s.pointer.choice_min_wp_m)
    ev = pointer.update(step, st.x, st.y, st.yaw, seen)
    if ev is not None and (pointer.current or FINAL_TOKEN) != token:
        token = pointer.current or FINAL_TOKEN
        pred = predictor.predict(net_in, token)
    goal, held = _approach_goal(predictor, net_in, pred, token, s, alts)
    commit = _commitment(st, pred, token, held, s)
    if commit is not None and not held:
        goal = commit
    return Decision(token, pred, goal, held, commit, choice, ev)


def _commitment(st: EpisodeState, pred, token: str, held: bool, s: ReplaySettings) -> np.ndarray | None:
    """Through a junction: the waypoint of the step where the junction centre came within ``commit_m``, kept in
    the world (the network's waypoint flips between branches while the car is inside the junction). Returns
    the kept point in the ego frame while it holds (None otherwise); updates ``st.committed`` / ``st.armed``."""
    if s.commit_m is None:
        return None
    wp = np.asarray(pred.waypoint_ego, np.float64)
    commit = None
    near = pred.scene.junction_ahead >= s.pointer.junction_prob and float(pred.scene.junction_dist_m) <= s.commit_m
    kept = st.committed
    if kept is not None:
        c = world2ego_points_2d(np.array([[kept.x, kept.y]]), st.x, st.y, st.yaw)[0]
        if kept.token != token or c[0] < s.commit_min_ahead_m or kept.steps >= s.commit_steps:
            st.committed = None
        else:
            kept.steps += 1
            commit = c
    elif near and st.armed and not held and float(wp[0]) >= s.commit_min_ahead_m:
        wx, wy, _ = _ego2world(st.x, st.y, st.yaw, float(wp[0]), float(wp[1]), 0.0)
        st.committed, st.armed = Commitment(token, wx, wy, 0), False
    if not near and st.committed is None:
        st.armed = True
    return commit


def _record(st: EpisodeState, step: int, step_offset: int, pointer: TokenPointer, d: Decision, res, ms) -> dict:
    """One row of steps.csv (keys = its columns, documented in the README): the pose at the start of the step
    (where the BEV was queried), world frame; waypoint, hold and commit points in the ego frame."""
    pred = d.pred
    rec = {"step": step_offset + step, "route_step": step, "x_world_m": st.x, "y_world_m": st.y, "yaw_world_rad": st.yaw,
           "token": d.token, "tokens_consumed": pointer.index, "wp_x_ego_m": float(pred.waypoint_ego[0]),
           "wp_y_ego_m": float(pred.waypoint_ego[1]), "plan_status": res.status, "plan_reason": res.reason,
           "plan_len_m": res.length_m, "ms_bev": ms[0], "ms_wgn": ms[1],
           "ms_plan": ms[2], "plan_notes": "; ".join(res.notes), **{f"scene_{k}": v for k, v in pred.scene.as_dict().items()}}
    if d.commit is not None:
        rec["commit_x_ego_m"], rec["commit_y_ego_m"] = round(float(d.commit[0]), 2), round(float(d.commit[1]), 2)
    if d.held:
        rec["hold_x_ego_m"], rec["hold_y_ego_m"] = round(float(d.goal[0]), 2), round(float(d.goal[1]), 2)
    if d.choice is not None:
        rec["choice_left_m"], rec["choice_right_m"] = round(d.choice[0], 2), round(d.choice[1], 2)
    if d.event is not None:
        ev = d.event
        rec["pointer_event"] = f"{ev.manoeuvre} ({'consumed ' + ev.token if ev.consumed else 'kept ' + str(ev.token)})"
    rec["failure"] = ""
    return rec


def _move(st: EpisodeState, res, free, s: ReplaySettings) -> float:
    """Drive ``step_m`` along the plan (pure pursuit); returns the distance moved."""
    dx, dy, dyaw = pure_pursuit(res.path, s.step_m, s.lookahead_m, free)
    nx, ny, nyaw = _ego2world(st.x, st.y, st.yaw, dx, dy, dyaw)
    moved = math.hypot(nx - st.x, ny - st.y)
    st.distance_m += moved
    st.x, st.y, st.yaw = nx, ny, nyaw
    st.trajectory.append((st.x, st.y, st.yaw))
    return moved


def run_episode(db, predictor, task: RouteTask, settings: ReplaySettings, logger=None, step_offset: int = 0) -> EpisodeResult:
    """Drive one route closed-loop. The map database (``db.bev`` / ``db.occupancy`` at the virtual pose) is
    the only view of the world. The planner always plans on the semantic BEV (drivable = road + lane
    marking); a network without semantics (``ed-nosem``) reads the occupancy BEV. ``step_offset`` shifts the
    global step index (``step`` of the records and the recording's timeline; ``route_step`` counts from 1 per
    route) so several routes can share one recording. The logger sees the route begin, every step after the
    judge has ruled on it (so the step's record holds ``gt_waypoints_passed``, ``dist_to_route_m`` and
    ``failure``), the trajectory as it grows, and the outcome; what it logs never feeds back into the loop.

    Each step: perceive (map -> BEV) -> choose the goal (network, pointer, hold / commit) -> plan (RRT*) ->
    move (pure pursuit) -> the judge rules (:class:`~kitti_lang.replay.judge.Judge`)."""
    from kitti_lang.viz import NullLogger

    logger = logger or NullLogger()
    spec = predictor.spec
    s = settings
    pointer = TokenPointer(list(task.tokens), s.pointer, require_choice=True)
    judge = Judge(task, s)
    st = EpisodeState(*task.start)
    st.trajectory.append(st.pose)
    step = 0
    logger.begin_route(step_offset + 1, task.route_id, task.instruction, list(task.tokens), task.gt_route_xy,
                       task.gt_waypoints_xy)
    for step in range(1, judge.max_steps + 1):
        t0 = time.perf_counter()
        bev, net_in = _perceive(db, predictor, st)
        t1 = time.perf_counter()
        d = _choose_goal(predictor, pointer, net_in, st, step, s)
        t2 = time.perf_counter()
        free = free_space(bev, s.planner, spec)
        res = plan(bev, d.goal, settings=s.planner, spec=spec, seed=planner_seed(s.seed, step), free=free)
        t3 = time.perf_counter()
        rec = _record(st, step, step_offset, pointer, d, res, (1e3 * (t1 - t0), 1e3 * (t2 - t1), 1e3 * (t3 - t2)))
        wp = np.asarray(d.pred.waypoint_ego)
        if res.status == "failed":
            st.plan_failures += 1
            st.records.append(rec)
            if st.plan_failures >= s.max_plan_failures:
                st.failure = rec["failure"] = "no plan"
            logger.log_step(step_offset + step, st.pose, bev, wp, res.path, d.token, rec)
            if st.failure == "no plan":
                break
            continue
        st.plan_failures = 0
        moved = _move(st, res, free, s)
        ruling = judge.rule(step, st.x, st.y, moved)
        rec["gt_waypoints_passed"] = ruling.waypoints_passed
        rec["dist_to_route_m"] = ruling.dist_to_route_m
        st.records.append(rec)
        if ruling.verdict is not None:
            st.failure = rec["failure"] = ruling.verdict
        # logged after the judge, so the recording holds gt_waypoints_passed, dist_to_route_m and the failure
        pose = (rec["x_world_m"], rec["y_world_m"], rec["yaw_world_rad"])  # the step's start (x, y moved on)
        logger.log_step(step_offset + step, pose, bev, wp, res.path, d.token, rec)
        logger.log_trajectory(np.array(st.trajectory)[:, :2])
        if ruling.verdict is not None:
            break
    if st.records and st.records[-1]["failure"] != st.failure:  # a step limit reached on a failed plan
        st.records[-1]["failure"] = st.failure
    logger.end_route(step_offset + step, task.route_id, st.failure == "", st.failure, st.trajectory[-1])
    return EpisodeResult(
        route_id=task.route_id, instruction=task.instruction, tokens=list(task.tokens), success=st.failure == "",
        failure=st.failure, steps=step, distance_m=st.distance_m, waypoints_passed=judge.passed,
        waypoints_total=judge.waypoints_total, tokens_consumed=pointer.index, trajectory=np.array(st.trajectory),
        records=st.records, gt_tokens=[t for t in task.gt_tokens if t],
        pointer_events=[ev.__dict__ for ev in pointer.events])
