"""Judging a predicted waypoint against the road graph: is it on the correct branch, and how far is it from
the ground-truth waypoint. Reused by the evaluation stage (the Table VI sweep calls :func:`judge` at
annotated decision points with perturbed yaw). No torch here.

The ground truth (:func:`kitti_lang.truth.labels.goal_of`) is either a **branch decision** (the GT point
lies on the option's branch lane, past the junction exit) or not (the branch is not in view yet: the GT
point lies on the road ahead, or inside the junction on the way into the option).

- Decision: the predicted waypoint is assigned to the nearest of ``ahead`` (the ego's lane up to the junction
  entry) and each offered option's branch lane (from its exit, 25 m). **Correct** when that is the GT
  option and the waypoint lies on the carriageway of the branch road (kerb to kerb with parking strips, plus
  ``CARRIAGEWAY_MARGIN_M``;
  any lane: "on the correct branch"). A waypoint that stops before the junction, or turns the wrong way,
  is wrong.
- Not a decision: the candidate polylines are ``ahead`` (the lane up to the entry, or the whole road ahead
  when there is no junction) and each option's route from the entry through the junction onto its branch.
  **Correct** when the waypoint lies within ``on_branch_tol_m`` of the GT polyline, or on the carriageway of
  the GT's roads, and no other polyline is nearer by more than ``TIE_M`` (routes share their first metres in
  the junction), and, on ``ahead``, at least ``MIN_AHEAD_M`` (or, near a dead end, nearly as far as the GT)
  ahead of the ego along the lane.

Tokens whose option is undefined here (going straight at the stem of a T) are not judged (``None``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kitti_lang.truth.labels import BRANCHES, LabelSettings, LocalRoads, ego_to_world, goal_of, local_roads, resolve_option
from kitti_lang.truth.polyline import distance_to, nearest_on_polyline

MIN_AHEAD_M = 2.0
TIE_M = 0.75
CARRIAGEWAY_MARGIN_M = 0.5


@dataclass(frozen=True)
class Judgement:
    token: str
    option: str  # what the token asks for here
    gt_label: str  # 'ahead' or the option whose route the GT waypoint lies on
    decision: bool  # the GT waypoint lies on the option's branch lane
    pred_label: str  # nearest candidate polyline of the predicted waypoint
    correct: bool
    distance_m: float  # predicted to GT waypoint
    off_m: float  # predicted waypoint to the GT polyline
    gt_ego: np.ndarray  # (2,)

    def as_dict(self) -> dict:
        return {"token": self.token, "option": self.option, "gt_label": self.gt_label, "decision": self.decision,
                "pred_label": self.pred_label, "correct": self.correct, "distance_m": round(self.distance_m, 3),
                "off_m": round(self.off_m, 3), "gt_ego": [round(float(v), 3) for v in self.gt_ego]}


def candidate_polylines(roads: LocalRoads, decision: bool) -> dict[str, np.ndarray]:
    """The polylines a waypoint is assigned to (see the module docstring)."""
    out = {"ahead": roads.approach()}
    if roads.junction is not None:
        for o in BRANCHES:
            if o in roads.routes:
                out[o] = roads.exit_polyline(o) if decision else roads.branch_polyline(o)
    return out


def judge_roads(roads: LocalRoads, pose, token: str, waypoint_ego, spec,
                settings: LabelSettings | None = None) -> Judgement | None:
    """:func:`judge` for an already computed :class:`LocalRoads` (the dataset builder keeps them)."""
    st = settings or LabelSettings()
    option = resolve_option(token, roads)
    if option is None:
        return None
    goal = goal_of(roads, option, pose, spec, st)
    wp = np.asarray(waypoint_ego, dtype=np.float64).reshape(2)
    pw = ego_to_world(pose, wp)
    polys = candidate_polylines(roads, goal.decision)
    dists = {k: float(distance_to(P, pw)[0]) for k, P in polys.items()}
    pred_label = min(dists, key=dists.get)
    off = dists[goal.label]
    on_road = roads.on_carriageway(goal.label, pw, CARRIAGEWAY_MARGIN_M) <= 0.0
    if goal.decision:
        ok = pred_label == goal.label and on_road
    else:
        ok = (off <= st.on_branch_tol_m or on_road) and off <= dists[pred_label] + TIE_M
        if ok and goal.label == "ahead":
            route = roads.routes[option]
            arc = nearest_on_polyline(route.points, pw[0], route.s).arc
            ok = arc >= min(MIN_AHEAD_M, goal.arc - 0.5)
        if ok:
            pred_label = goal.label
    return Judgement(token, option, goal.label, goal.decision, pred_label, bool(ok),
                     float(np.linalg.norm(wp - goal.ego)), off, goal.ego.copy())


def judge(graph, pose, token: str, waypoint_ego, *, heading: float | None = None, road: int | None = None,
          spec=None, settings: LabelSettings | None = None) -> Judgement | None:
    """Judge a predicted waypoint (ego frame, metres) for ``token`` with the ego at ``pose`` = (x, y, yaw).

    ``heading`` is the travel direction of the road the car follows (default: the pose's yaw; pass the
    unperturbed heading in a perturbation sweep); ``road`` pins the road id when it is known. Returns None
    when the token's option is undefined here."""
    from kitti_lang.bev import BevSpec

    spec = spec or BevSpec()
    st = settings or LabelSettings()
    x, y, yaw = pose
    roads = local_roads(graph, (x, y), yaw if heading is None else heading, st, road=road)
    return judge_roads(roads, (x, y, yaw), token, waypoint_ego, spec, st)
