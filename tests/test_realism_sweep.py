"""The sweep's realism axes: label noise at class boundaries, map sparsity and maps from other pose sources
(on the real labelled map of drive00 frames 0-2); the default sweep has no extra condition and no extra column."""

from __future__ import annotations

import numpy as np
import pytest
from pydantic import ValidationError

from kitti_lang.data.kitti import KittiSequence
from kitti_lang.data.labels import default_taxonomy
from kitti_lang.eval.sweep import (MapCondition, SweepSettings, localiser, map_conditions, split_conditions,
                                   with_label_noise)
from kitti_lang.frames import se2_to_se3, se3_to_se2
from kitti_lang.mapdb import MapDB, build_db

from tests.conftest import SHARED_KITTI


@pytest.fixture(scope="module")
def db(tmp_path_factory) -> MapDB:
    seq = KittiSequence(SHARED_KITTI / "drive00", "00")
    return MapDB.open(build_db(seq, "gt", [0, 1, 2], db_root=tmp_path_factory.mktemp("db")))


def test_default_sweep_has_only_the_clean_map():
    st = SweepSettings()
    assert map_conditions(st) == [MapCondition()] and MapCondition().is_clean
    assert st.label_noise == [] and st.map_every == [] and st.map_poses == []
    st = SweepSettings(label_noise=[0.1, 0.1], map_every=[4], map_poses=["kiss-icp"])
    assert [c.name for c in map_conditions(st)] == ["clean map", "label noise 0.1", "every 4 scans", "kiss-icp poses"]
    for bad in ({"label_noise": [0.0]}, {"label_noise": [1.5]}, {"map_every": [1]}, {"map_poses": ["gt"]}):
        with pytest.raises(ValidationError):
            SweepSettings(**bad)


def test_split_conditions_gives_the_clean_rows_unchanged():
    import pandas as pd

    clean = [{"seq": "00", "model": "cnn-d", "angle": 0.0, "correct": True}]
    cond = MapCondition(every=4)
    rows = clean + [{**clean[0], "correct": False, "map": cond.name, **cond.as_dict()}]
    a, b = split_conditions(pd.DataFrame(rows))
    assert a.to_dict("records") == clean and list(a.columns) == ["seq", "model", "angle", "correct"]
    assert b["map"].tolist() == ["every 4 scans"] and b["map_every"].tolist() == [4]
    a, b = split_conditions(pd.DataFrame(clean))
    assert b is None and a.to_dict("records") == clean


def test_label_noise_flips_boundary_voxels_to_a_neighbours_class(db):
    _, cls, _ = db.points_world()
    cls = np.asarray(cls)
    lut = default_taxonomy().class_to_channel_lut
    noisy = with_label_noise(db, 1.0, seed=0)
    new = np.asarray(noisy.points_world()[1])
    flipped = new != cls
    assert 0.02 < flipped.mean() < 0.5  # every boundary voxel, and only those
    assert (lut[new[flipped]] != lut[cls[flipped]]).all()  # always to another BEV channel
    assert set(np.unique(new[flipped]).tolist()) <= set(np.unique(cls).tolist())  # a class of the map, not invented
    assert "flipped" in noisy.meta["classes_replaced"]
    # flips sit next to the new class: a 4-neighbour voxel at the same height holds it
    xyz = np.asarray(db.points_world()[0], np.float64)
    q = np.floor(xyz / db.settings.voxel_size).astype(np.int64)
    where = {tuple(k): c for k, c in zip(q.tolist(), cls.tolist())}
    for i in np.flatnonzero(flipped)[:200]:
        nb = [where.get((q[i, 0] + dx, q[i, 1] + dy, q[i, 2])) for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))]
        assert new[i] in nb
    # a share flips that share of them, deterministically in the seed
    half = np.asarray(with_label_noise(db, 0.5, seed=0).points_world()[1])
    assert abs((half != cls).sum() / flipped.sum() - 0.5) < 0.03
    assert np.array_equal(half, np.asarray(with_label_noise(db, 0.5, seed=0).points_world()[1]))
    assert not np.array_equal(half, np.asarray(with_label_noise(db, 0.5, seed=1).points_world()[1]))
    # the BEV changes along class borders, the map's geometry does not
    pose = db.frame_pose2d(0)
    a, b = db.bev(*pose), noisy.bev(*pose)
    assert 0.005 < (a != b).mean() < 0.3
    assert np.array_equal(db.occupancy(*pose), noisy.occupancy(*pose))


def test_localiser_maps_a_true_pose_into_a_drifted_map():
    rng = np.random.default_rng(3)
    gt = np.stack([se2_to_se3(float(i), float(rng.normal()), 0.01 * i, 1.0) for i in range(30)])
    same = localiser(gt, gt, np.arange(0, 30, 10))
    assert np.allclose(same((4.0, 1.0, 0.2), 12), (4.0, 1.0, 0.2))
    D = se2_to_se3(2.0, -1.0, 0.1)  # the drifted map: every estimate moved by D
    est = D @ gt
    moved = localiser(gt, est, np.arange(0, 30, 10))((4.0, 1.0, 0.2), 12)
    assert np.allclose(moved, se3_to_se2(D @ se2_to_se3(4.0, 1.0, 0.2)))
