"""Waypoint accuracy of a trained network on held-out worlds, at yaw perturbations (the paper's Table VI
protocol on our worlds): per token, per |perturbation|, per world, and the scene head's accuracy.

An evaluation set is :func:`kitti_lang.waypoint.dataset.sample_world` with ``yaws_deg`` (each base pose at
every perturbation, random sign, no lateral offset); each (sample, token) whose option is defined is judged
by :func:`kitti_lang.waypoint.metrics.judge_roads`.

- ``correct`` (branch accuracy): share of judged (sample, token) pairs that are correct;
- ``decision`` rows: only the pairs whose GT branch is in view (the hard ones: a turn or a straight through
  a visible junction), split by where the ego is: *approaching* (at least ``APPROACH_M`` before the junction
  centre along the lane: the decision points of Table VI) or *in the junction* (closer: there a large yaw
  offset from the approach road is a small one from the crossing road, so the travel direction, and with it
  the label, cannot be read off the static map; reported apart); ``all`` rows add the road-ahead cases;
- ``dist_m``: median distance from the predicted to the GT waypoint.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from kitti_lang.waypoint.dataset import WgnData
from kitti_lang.waypoint.metrics import judge_roads
from kitti_lang.language.tokens import TOKENS
from kitti_lang.truth.labels import local_roads
from kitti_lang.waypoint.settings import LabelSettings

APPROACH_M = 6.0


@dataclass
class EvalRecords:
    """One row per judged (sample, token)."""

    world: np.ndarray  # (M,) str
    token: np.ndarray  # (M,) str
    yaw_deg: np.ndarray  # (M,) |perturbation| rounded to a degree
    decision: np.ndarray  # (M,) bool
    gt_label: np.ndarray  # (M,) str
    correct: np.ndarray  # (M,) bool
    dist_m: np.ndarray  # (M,)
    jdist_m: np.ndarray  # (M,) along the lane to the next junction centre (inf: none)

    @property
    def approach(self) -> np.ndarray:
        """Decision pairs with the ego at least APPROACH_M before the junction centre."""
        return self.decision & (self.jdist_m >= APPROACH_M)

    @property
    def in_junction(self) -> np.ndarray:
        return self.decision & (self.jdist_m < APPROACH_M)

    def __len__(self) -> int:
        return len(self.correct)


def sample_roads(data: WgnData, graphs: dict, labels: LabelSettings | None = None) -> list:
    """The :class:`LocalRoads` of every sample (computed once, shared by every model judged)."""
    labels = labels or LabelSettings()
    return [local_roads(graphs[data.worlds[data.world[i]]], data.pose[i, :2], float(data.heading[i]), labels,
                        road=int(data.road[i])) for i in range(len(data))]


def judge_dataset(data: WgnData, waypoints: np.ndarray, graphs: dict, spec,
                  labels: LabelSettings | None = None, roads_list: list | None = None) -> EvalRecords:
    """Judge predicted waypoints (N, 8, 2) of every sample and token against the road graphs by world name."""
    labels = labels or LabelSettings()
    roads_list = roads_list or sample_roads(data, graphs, labels)
    rows = {k: [] for k in EvalRecords.__dataclass_fields__}
    for i in range(len(data)):
        pose = tuple(float(v) for v in data.pose[i])
        roads = roads_list[i]
        yaw = int(round(abs(math.degrees(float(data.dyaw[i])))))
        for k, t in enumerate(TOKENS):
            j = judge_roads(roads, pose, t, waypoints[i, k], spec, labels)
            if j is None:
                continue
            rows["world"].append(data.worlds[data.world[i]])
            rows["token"].append(t)
            rows["yaw_deg"].append(yaw)
            rows["decision"].append(j.decision)
            rows["gt_label"].append(j.gt_label)
            rows["correct"].append(j.correct)
            rows["dist_m"].append(j.distance_m)
            rows["jdist_m"].append(roads.junction.distance_m if roads.junction is not None else np.inf)
    return EvalRecords(**{k: np.asarray(v) for k, v in rows.items()})


def scene_accuracy(data: WgnData, scene_pred: np.ndarray) -> dict:
    """Scene head vs labels: accuracy of junction-in-view, of each branch flag and the light (where a junction
    is in view), and the median |distance error| (m)."""
    lab = data.scene
    j = lab[:, 0] > 0.5
    out = {"junction": float(np.mean((scene_pred[:, 0] > 0.5) == j))}
    for k, name in ((2, "left"), (3, "straight"), (4, "right"), (5, "traffic_light")):
        out[name] = float(np.mean((scene_pred[j, k] > 0.5) == (lab[j, k] > 0.5))) if j.any() else float("nan")
    out["dist_err_m"] = float(np.median(np.abs(scene_pred[j, 1] - lab[j, 1]))) if j.any() else float("nan")
    out["samples"] = int(len(lab))
    out["junction_samples"] = int(j.sum())
    return out


def table(rec: EvalRecords, by: str, mask: np.ndarray | None = None) -> dict:
    """{value of ``by``: (accuracy %, median distance m, count)} over the rows in ``mask``."""
    m = np.ones(len(rec), bool) if mask is None else mask
    col = getattr(rec, by)
    out = {}
    for v in sorted(set(col[m].tolist()), key=lambda v: (TOKENS.index(v) if v in TOKENS else v) if by == "token" else v):
        s = m & (col == v)
        out[v] = (100.0 * float(rec.correct[s].mean()), float(np.median(rec.dist_m[s])), int(s.sum()))
    return out


def summary(rec: EvalRecords) -> dict:
    def pct(m):
        return 100.0 * float(rec.correct[m].mean()) if m.any() else float("nan")

    return {"all": pct(np.ones(len(rec), bool)), "decision": pct(rec.approach), "in_junction": pct(rec.in_junction),
            "n_all": int(len(rec)), "n_decision": int(rec.approach.sum()), "n_in_junction": int(rec.in_junction.sum()),
            "dist_m": float(np.median(rec.dist_m)) if len(rec) else float("nan")}
