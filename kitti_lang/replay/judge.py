"""The judge of an episode: the only part of the replay that reads the ground truth, and only the annotated
route's (its reference drive and its waypoints, from the route annotations; never the road graph).

The loop hands it the pose after every move and reads back one :class:`Ruling`; nothing the judge knows
feeds the driving. Verdicts: success (``""``) when every ground-truth waypoint has been passed in order (the
last one is the destination), ``wrong turn`` (further than ``off_route_m`` from the reference drive), ``stuck``
(no progress for ``stuck_steps`` steps) and ``step limit`` (``max_steps``, from the route's length). The loop
adds ``no plan`` itself (the planner failed ``max_plan_failures`` steps in a row): that verdict needs no truth.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kitti_lang.truth.polyline import distance_to

VERDICTS = ("", "wrong turn", "no plan", "stuck", "step limit")  # every value of EpisodeResult.failure


@dataclass(frozen=True)
class Ruling:
    waypoints_passed: int
    dist_to_route_m: float
    verdict: str | None  # None: drive on; "": success; else the failure


class Judge:
    """Rules on one episode (``task``: a :class:`~kitti_lang.replay.loop.RouteTask`) under ``settings`` (a
    :class:`~kitti_lang.replay.loop.ReplaySettings`)."""

    def __init__(self, task, settings):
        self._route = task.gt_route_xy
        self._waypoints = task.gt_waypoints_xy
        self._s = settings
        length = float(np.linalg.norm(np.diff(task.gt_route_xy, axis=0), axis=1).sum())
        self.max_steps = int(settings.step_budget_factor * length / settings.step_m) + 20
        self.passed = 0  # next ground-truth waypoint
        self._stuck = 0

    @property
    def waypoints_total(self) -> int:
        return len(self._waypoints)

    def rule(self, step: int, x: float, y: float, moved: float) -> Ruling:
        """The ruling after step ``step`` moved the car ``moved`` metres to world (x, y)."""
        s = self._s
        self._stuck = self._stuck + 1 if moved < 0.2 * s.step_m else 0
        p = np.array([x, y])
        while self.passed < len(self._waypoints) and np.linalg.norm(p - self._waypoints[self.passed]) <= s.waypoint_radius_m:
            self.passed += 1
        off = float(distance_to(self._route, p)[0])
        verdict = None
        if self.passed == len(self._waypoints):
            verdict = ""
        elif off > s.off_route_m:
            verdict = "wrong turn"
        elif self._stuck >= s.stuck_steps:
            verdict = "stuck"
        elif step == self.max_steps:
            verdict = "step limit"
        return Ruling(self.passed, off, verdict)
