"""The shipped checkpoints on a town none of them was trained on (the replay tests' small town, seed 11):
the waypoint lies on the branch the token asks for, the scene head sees the junctions, CNN-D beats the
baselines."""

from __future__ import annotations

import numpy as np
import pytest

from kitti_lang.bev import BevSpec
from kitti_lang.waypoint.dataset import LabelWorld, sample_world
from kitti_lang.waypoint.evaluate import judge_dataset, scene_accuracy
from kitti_lang.waypoint.settings import MODEL_NAMES, LabelSettings, SamplingSettings

SPEC = BevSpec()
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def unseen(small_town_root):
    from kitti_lang.data.kitti import KittiSequence
    from kitti_lang.mapdb import MapDB
    from kitti_lang.sources import SourceInfo
    from kitti_lang.truth.roadgraph import RoadGraph

    root = small_town_root
    db = MapDB.for_sequence(KittiSequence(root, "small"), SourceInfo("town", "small", root, "--root"), poses="gt",
                            workers=1)
    graph = RoadGraph.load(root / "sequences" / "small" / "roadgraph.json")
    world = LabelWorld("small", graph, db.bev, db.occupancy, {"kind": "town"}, "small-test")
    data = sample_world(world, 50, SamplingSettings(poses=50, junction_share=0.8), LabelSettings(), SPEC, seed=0,
                        yaws_deg=(0, 45), lateral=False)
    return world, data


def test_shipped_networks_choose_the_branch_of_the_token(unseen):
    from kitti_lang.waypoint import WaypointPredictor

    world, data = unseen
    acc = {}
    for name in MODEL_NAMES:
        p = WaypointPredictor.load(name)
        out = p.predict_grid(data.bev if p.input_kind == "semantic" else data.occ)
        rec = judge_dataset(data, out["waypoint"], {"small": world.graph}, SPEC)
        m = rec.approach
        assert m.sum() > 40
        acc[name] = {y: float(rec.correct[m & (rec.yaw_deg == y)].mean()) for y in (0, 45)}
        if name == "cnn-d":
            sc = scene_accuracy(data, out["scene"])
            assert sc["junction"] > 0.85 and sc["left"] > 0.8 and sc["right"] > 0.8, sc
    assert acc["cnn-d"][0] >= 0.9 and acc["cnn-d"][45] >= 0.85, acc
    assert np.mean(list(acc["cnn-d"].values())) > np.mean(list(acc["ed-nosem"].values())), acc
