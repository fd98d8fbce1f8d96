"""The planner's error type (bad inputs; a plan that finds no path is a result, not an error)."""

from kitti_lang.errors import KittiLangError


class PlanningError(KittiLangError):
    """Invalid planner input: BEV shape/dtype/values, goal, or a grid spec that does not fit the settings."""
