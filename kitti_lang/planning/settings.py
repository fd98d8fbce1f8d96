"""Planner settings (pydantic, ``extra="forbid"``)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator


class PlannerSettings(BaseModel):
    """Everything :func:`kitti_lang.planning.plan` needs besides the BEV and the goal.

    The search is bounded by ``max_iterations`` (deterministic); ``max_wall_ms`` is only a safety cap for
    pathological inputs. A result cut by the wall cap is not reproducible and says so in its ``notes``.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    state_space: Literal["reeds-shepp", "dubins", "se2"] = "reeds-shepp"
    turning_radius_m: float = Field(5.0, gt=0, description="minimum turning radius (reeds-shepp, dubins)")
    planner: Literal["rrtstar", "informed-rrtstar"] = "rrtstar"
    try_direct: bool = Field(
        True, description="first try the single steering curve start->goal (optimal when collision-free)")
    max_iterations: int = Field(150, gt=0, description="RRT* iteration budget per attempt (deterministic)")
    restarts: int = Field(4, ge=1, description="RRT* attempts, each a fresh tree with a derived seed")
    repair_approximate: bool = Field(
        True, description="join an approximate RRT* path to the goal with one steering curve when one is free")
    stop: Literal["first-solution", "cost", "budget"] = Field(
        "first-solution", description="when RRT* stops before its budget: at its first exact solution (then the "
        "path is shortcut; fastest), once its cost <= stop_cost_factor x the start-goal steering distance, or never")
    stop_cost_factor: float = Field(1.25, gt=1)
    max_wall_ms: float = Field(
        2000.0, gt=0, description="wall-time safety cap for the RRT* attempts of one call; when it fires the "
        "result is not reproducible (recorded in notes). The iteration budget is the real bound")
    range_m: float = Field(9.0, gt=0, description="RRT* extension range")
    goal_bias: float = Field(0.3, ge=0, le=1)
    rewire_factor: float = Field(1.1, gt=0, description="RRT* k-nearest rewiring factor (OMPL default 1.1)")
    goal_tolerance_m: float = Field(0.5, gt=0, description="goal threshold in the state space's distance")
    goal_yaw_tolerance_deg: float = Field(
        30.0, ge=0, le=90, description="goal headings within +- this of the nominal one are accepted")
    goal_yaw_samples: int = Field(5, ge=1, description="goal headings tried (nominal first), spread over the tolerance")
    shortcut_spacing_m: float = Field(2.0, gt=0, description="vertex spacing for the second shortcut pass")
    car_width_m: float = Field(1.8, gt=0)
    car_length_m: float = Field(4.5, gt=0)
    inflation_margin_m: float = Field(0.1, ge=0, description="clearance added to half the car width")
    blind_radius_m: float = Field(6.0, ge=0, description="near the ego, unlabelled gaps between road cells up to "
                                  "this size count as drivable: the LiDAR's blind circle around a recorded pose")
    fill_holes_m: float = Field(0.75, ge=0, description="unlabelled gaps in the road narrower than about twice this "
                                "(sparse map coverage) count as drivable; observed obstacles never do")
    preferred_clearance_m: float | None = Field(
        None, gt=0, description="first plan keeping the car's centre this far from every non-drivable cell (kerbs, "
        "parked cars): a path that keeps to the middle of the road space instead of grazing the inner kerb of a turn "
        "across the oncoming lane; when that finds no exact path (a narrow road), plan with the car's inflation. "
        "None: off")
    preferred_goal_shift_m: float = Field(
        2.0, ge=0, description="the preferred-clearance plan is used only if its goal moved at most this far")
    preferred_max_detour: float = Field(1.3, ge=1, description="... and only a forward path at most this times (+1 m) "
                                        "the straight distance to its goal")
    preferred_restarts: int = Field(1, ge=0, description="RRT* attempts with the preferred clearance (0: direct curve only)")
    plan_resolution_m: float = Field(0.5, gt=0, description="cell size of the planning grid (a multiple of the BEV's)")
    check_step_m: float | None = Field(None, gt=0, description="collision-check step along motions; default half a planning cell")
    path_step_m: float = Field(0.1, gt=0, description="spacing of the returned path's points")
    min_fallback_m: float = Field(1.0, gt=0, description="shortest fallback worth returning; shorter -> failed")
    creep_m: float = Field(3.0, gt=0, description="length of the straight in-lane creep fallback")
    seed: int = Field(1, ge=0, description="RNG seed; each plan() call reseeds OMPL with it (see planning docs)")

    @model_validator(mode="after")
    def _check(self):
        if self.check_step_m is not None and self.check_step_m > self.plan_resolution_m:
            raise ValueError(
                f"check_step_m={self.check_step_m} exceeds plan_resolution_m={self.plan_resolution_m}; "
                "motions would skip cells")
        return self

    @property
    def inflation_radius_m(self) -> float:
        return 0.5 * self.car_width_m + self.inflation_margin_m

    @property
    def step_m(self) -> float:
        return self.check_step_m if self.check_step_m is not None else 0.5 * self.plan_resolution_m
