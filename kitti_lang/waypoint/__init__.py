"""Waypoint generation (paper Sec. III-B to III-D): the WGN CNN-D and the encoder-decoder baselines,
their road-graph labels, datasets, training and evaluation. The only torch import point of this stage:
torch is imported lazily, by the modules that need it (``nets``, ``losses``, ``train``, ``predictor``).

Public API::

    WaypointPredictor.load(model="cnn-d" | "ed" | "ed-nosem", path=None, threads=1)
        .predict(bev, token) -> Prediction(waypoint_ego (2,), sigma (2,), scene: SceneInfo, ...)
        .predict_batch(bevs, tokens), .predict_tokens(bev, tokens), .predict_grid(bevs)
        .input_kind  ("semantic": MapDB.bev (H, W) image; "occupancy": MapDB.occupancy (2, H, W))
    judge(graph, pose, token, waypoint_ego, heading=..., road=...) -> Judgement | None   (metrics, no torch)
    local_roads / goal_of / resolve_option / scene_of                                  (labels, no torch)
"""

from __future__ import annotations

from kitti_lang.waypoint.metrics import Judgement, judge, judge_roads
from kitti_lang.language.tokens import TOKENS
from kitti_lang.truth.labels import goal_of, local_roads, resolve_option, scene_of
from kitti_lang.waypoint.settings import MODEL_NAMES, WgnSettings, preset

__all__ = ["MODEL_NAMES", "TOKENS", "Judgement", "Prediction", "SceneInfo", "WaypointPredictor", "WgnSettings",
           "goal_of", "judge", "judge_roads", "local_roads", "preset", "resolve_option", "scene_of"]


def __getattr__(name):  # the predictor imports torch: load it only when asked for
    if name in ("WaypointPredictor", "Prediction", "SceneInfo"):
        from kitti_lang.waypoint import predictor

        return getattr(predictor, name)
    raise AttributeError(f"module 'kitti_lang.waypoint' has no attribute {name!r}")
