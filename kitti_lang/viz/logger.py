"""The replay loop's logger protocol and the do-nothing logger (no rerun import here)."""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable
from collections.abc import Mapping

import numpy as np


@runtime_checkable
class ReplayLogger(Protocol):
    """What the closed-loop replay logs. World-frame arrays are in the world plane of docs/ARCHITECTURE.md
    (the velodyne frame of frame 0); ego-frame arrays are x forward, y left, metres.

    Call order: ``log_map`` / ``log_route`` once (static), then ``log_step`` per step (``step`` increasing),
    ``log_trajectory`` whenever the executed trajectory grows, and ``close`` at the end (also via ``with``).
    """

    def log_map(self, points_world: np.ndarray, class_ids: np.ndarray) -> None:
        """The database map: (N, 3) points and (N,) SemanticKITTI class ids."""

    def log_route(self, xy_world: np.ndarray, name: str = "gt") -> None:
        """A route polyline (M, 2), e.g. the ground-truth route ``"gt"``."""

    def log_step(self, step: int, pose_world: tuple[float, float, float], bev: np.ndarray,
                 waypoint_ego: np.ndarray, path_ego: np.ndarray, token: str | None,
                 info: Mapping[str, Any] | None = None) -> None:
        """One replay step: the pose (x, y, yaw), the (H, W) uint8 BEV, the predicted waypoint (2,), the
        planned path (M, 3) x, y, yaw, the current instruction token, and small extras (numbers -> plots)."""

    def log_trajectory(self, xy_world: np.ndarray) -> None:
        """The executed trajectory so far (K, 2)."""

    def close(self) -> None:
        """Flush and finish the recording."""


class NullLogger:
    """A logger that logs nothing: the loop always logs, this is the 'visualisation off' choice."""

    def log_map(self, points_world, class_ids) -> None:
        pass

    def log_route(self, xy_world, name: str = "gt") -> None:
        pass

    def log_step(self, step, pose_world, bev, waypoint_ego, path_ego, token, info=None) -> None:
        pass

    def log_trajectory(self, xy_world) -> None:
        pass

    def close(self) -> None:
        pass

    def __enter__(self) -> "NullLogger":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
