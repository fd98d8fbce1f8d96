"""The replay loop's logger protocol and the do-nothing logger (no rerun import here)."""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable
from collections.abc import Mapping

import numpy as np


@runtime_checkable
class ReplayLogger(Protocol):
    """What the closed-loop replay logs. World-frame arrays are in the world plane of docs/ARCHITECTURE.md
    (the velodyne frame of frame 0); ego-frame arrays are x forward, y left, metres. ``step`` is the global
    step index (the ``step`` column of steps.csv), increasing over the whole recording.

    Call order: ``log_map`` once and ``log_route`` for any routes to show from the start (static); then per
    route ``begin_route``, per step ``log_step`` and ``log_trajectory`` (the executed trajectory so far),
    and ``end_route`` with the outcome; ``close`` at the end (also via ``with``).
    """

    def log_map(self, points_world: np.ndarray, class_ids: np.ndarray) -> None:
        """The database map: (N, 3) points and (N,) SemanticKITTI class ids."""

    def log_route(self, xy_world: np.ndarray, name: str = "gt", waypoints_xy: np.ndarray | None = None) -> None:
        """A route's ground truth: polyline (M, 2) and waypoints (K, 2), shown (dimmed) before it runs."""

    def begin_route(self, step: int, name: str, instruction: str, tokens: list[str],
                    gt_route_xy: np.ndarray | None = None, gt_waypoints_xy: np.ndarray | None = None) -> None:
        """Route ``name`` starts at ``step`` (its first): instruction, NLE tokens and ground truth."""

    def log_step(self, step: int, pose_world: tuple[float, float, float], bev: np.ndarray,
                 waypoint_ego: np.ndarray, path_ego: np.ndarray, token: str | None,
                 info: Mapping[str, Any] | None = None) -> None:
        """One replay step: the pose (x, y, yaw) at its start, the (H, W) uint8 BEV, the predicted waypoint
        (2,), the planned path (M, 3) x, y, yaw, the current instruction token, and the step's record (the
        steps.csv row: numbers -> plots; ``tokens_consumed`` -> the pointer view)."""

    def log_trajectory(self, xy_world: np.ndarray) -> None:
        """The current route's executed trajectory so far (K, 2)."""

    def end_route(self, step: int, name: str, success: bool, failure: str,
                  final_pose: tuple[float, float, float]) -> None:
        """Route ``name`` ended at ``step``: success, or the failure ("wrong turn", ...) and where."""

    def close(self) -> None:
        """Flush and finish the recording."""


class NullLogger:
    """A logger that logs nothing: the loop always logs, this is the 'visualisation off' choice."""

    def log_map(self, points_world, class_ids) -> None:
        pass

    def log_route(self, xy_world, name: str = "gt", waypoints_xy=None) -> None:
        pass

    def begin_route(self, step, name, instruction, tokens, gt_route_xy=None, gt_waypoints_xy=None) -> None:
        pass

    def log_step(self, step, pose_world, bev, waypoint_ego, path_ego, token, info=None) -> None:
        pass

    def log_trajectory(self, xy_world) -> None:
        pass

    def end_route(self, step, name, success, failure, final_pose) -> None:
        pass

    def close(self) -> None:
        pass

    def __enter__(self) -> "NullLogger":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
