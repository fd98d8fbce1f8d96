"""Local planning for the closed-loop replay: OMPL RRT* on the BEV's inflated free space.

The only package in kitti-lang that imports ``ompl`` (in ``_ompl.py``, inside functions). Public API:

- :class:`PlannerSettings` (grid geometry: :class:`kitti_lang.bev.BevSpec`)
- :func:`plan` -> :class:`PlanResult` (exact / fallback / failed, with the reason recorded)
- :func:`advance_along` (pose a fixed arc length along a path), :func:`path_length`, :func:`reverse_length`
- :func:`free_space` -> :class:`FreeSpace` (the inflated grid every returned path is checked against)
- :func:`init_process` (optional worker initialiser: quiet OMPL logs)
- :class:`PlanningError`
"""

from kitti_lang.planning._ompl import init_process
from kitti_lang.planning.errors import PlanningError
from kitti_lang.planning.grid import DRIVABLE_CHANNELS, FreeSpace, drivable_mask, free_space
from kitti_lang.planning.path import advance_along, path_length, reverse_length
from kitti_lang.planning.planner import PlanResult, default_goal_yaw, plan
from kitti_lang.planning.settings import PlannerSettings

__all__ = [
    "DRIVABLE_CHANNELS", "FreeSpace", "PlanResult", "PlannerSettings", "PlanningError",
    "advance_along", "default_goal_yaw", "drivable_mask", "free_space", "init_process", "path_length", "plan",
    "reverse_length",
]
