"""Building synthetic sequences: KITTI layout round trip (kitti-lang, pykitti, KISS-ICP), determinism,
the cache contract, the road graph against the simulated labels, and the CLI."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np
import pytest

from kitti_lang.data.check import check_sequence
from kitti_lang.data.kitti import KittiSequence
from kitti_lang.frames import transform_points
from kitti_lang.synth.build import build_town, build_twin, ensure_twin
from kitti_lang.truth.roadgraph import RoadGraph
from kitti_lang.synth.town import TownSettings

SMALL_TOWN = TownSettings(seed=11, size_m=160)


def _digest(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def town_root(tmp_path_factory):
    root = tmp_path_factory.mktemp("town")
    build_town("small", root, SMALL_TOWN, slice(0, 160, 40), workers=1)
    return root


def test_town_layout_round_trip(town_root):
    seq = KittiSequence(town_root, "small")
    s = check_sequence(seq)
    assert s.n_scans == 4 and s.n_labels == 4 and s.partial
    assert 100_000 < s.points_median < 131_000
    V = seq.velo2world("gt")
    assert len(V) == seq.n_frames and np.allclose(V[0], np.eye(4), atol=1e-6)  # world = velodyne frame of frame 0
    steps = np.linalg.norm(np.diff(V[:, :3, 3], axis=0), axis=1)
    assert 0.1 < np.median(steps) < 1.0  # <= 10 m/s at 10 Hz
    assert seq.times[1] - seq.times[0] == pytest.approx(0.1)
    info = json.loads((seq.seq_dir / "synth.json").read_text())
    assert info["kind"] == "town" and info["settings"]["town"]["seed"] == 11


def test_town_loads_in_pykitti_and_kiss_icp(town_root):
    import pykitti
    from kiss_icp.datasets.kitti import KITTIOdometryDataset

    ds = pykitti.odometry(str(town_root), "small", frames=range(0, 160, 40))
    assert len(ds.velo_files) == 4
    velo = ds.get_velo(0)
    assert velo.shape[1] == 4 and velo.dtype == np.float32
    seq = KittiSequence(town_root, "small")
    assert np.allclose(np.linalg.inv(ds.calib.T_cam0_velo) @ ds.poses[1] @ ds.calib.T_cam0_velo, seq.velo2world("gt")[40])
    # KISS-ICP's KITTI loader needs a numeric sequence id (it calls int(sequence)): check it on a twin
    twin = town_root.parent / "twin04"
    build_twin("04", twin, slice(0, 30, 10), workers=1)
    kd = KITTIOdometryDataset(str(twin), "04")
    assert len(kd) == 3 and len(kd.gt_poses) == 271
    pts, _ = kd[0]
    assert pts.shape == (len(KittiSequence(twin, "04").scan(0)), 3)


def test_road_labels_lie_on_the_road_graph(town_root):
    """Points labelled road in the scans fall on the graph's drivable area, and the graph's road area is
    labelled road where the scans see it."""
    seq = KittiSequence(town_root, "small")
    g = RoadGraph.load(seq.seq_dir / "roadgraph.json")
    V = seq.velo2world("gt")
    inside, total, sidewalk_in = 0, 0, 0
    for f in seq.frames:
        pts = seq.scan(f)
        sem, _ = seq.labels(f)
        w = transform_points(V[f], pts[:, :3])
        road = np.isin(sem, (40, 60, 44))
        m = g.road_mask(w[road, 0], w[road, 1], with_parking=True, margin=0.5)
        inside += int(m.sum())
        total += int(road.sum())
        side = sem == 48
        sidewalk_in += int(g.road_mask(w[side, 0], w[side, 1], margin=-0.5).sum())
    assert total > 0 and inside / total > 0.97
    assert sidewalk_in < 0.01 * total


def test_same_seed_same_bytes_and_worker_count_does_not_matter(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    build_twin("04", a, slice(0, 80, 10), seed=3, workers=1)
    build_twin("04", b, slice(0, 80, 10), seed=3, workers=2)
    da, db = _digest(a), _digest(b)
    assert da == db and len(da) == 8 * 2 + 5
    c = tmp_path / "c"
    build_twin("04", c, slice(0, 10, 10), seed=4, workers=1)
    dc = _digest(c)
    assert dc["poses/04.txt"] == da["poses/04.txt"]
    assert dc["sequences/04/roadgraph.json"] != da["sequences/04/roadgraph.json"]


def test_town_same_seed_same_bytes(town_root, tmp_path):
    again = tmp_path / "again"
    build_town("small", again, SMALL_TOWN, slice(0, 160, 40), workers=1)
    assert _digest(again) == _digest(town_root)
    other = tmp_path / "other"
    build_town("small", other, TownSettings(seed=12, size_m=160), slice(0, 1), workers=1)
    assert (other / "poses/small.txt").read_bytes() != (town_root / "poses/small.txt").read_bytes()


def test_ensure_twin_builds_once_into_the_cache(_isolated_cache):
    root = ensure_twin("04", frames_step=100)
    assert root.parent == _isolated_cache / "twins" and root.name.startswith("04-")
    seq = KittiSequence(root, "04")
    assert seq.frames.tolist() == [0, 100, 200] and seq.n_frames == 271
    mtime = (root / "sequences/04/synth.json").stat().st_mtime_ns
    again = ensure_twin("04", frames_step=100)
    assert again == root and (root / "sequences/04/synth.json").stat().st_mtime_ns == mtime
    assert not [p for p in root.parent.iterdir() if p.name.startswith(".tmp")]
    assert ensure_twin("04", frames_step=50) != root  # other settings, other entry


def test_sources_fall_back_to_the_twin(_isolated_cache, monkeypatch, tmp_path):
    from kitti_lang.sources import open_sequence

    monkeypatch.setenv("KITTI_ROOT", str(tmp_path / "nothing-here"))
    seq, info = open_sequence("04")
    assert info.kind == "twin" and seq.root.parent == _isolated_cache / "twins"
    assert seq.frames.tolist() == list(range(0, 271, 10))  # the default twin: every 10th frame
    assert "no real scans" in info.describe()


def test_cli_twin_writes_and_reports(tmp_path, capsys):
    from kitti_lang.cli import main

    with pytest.raises(SystemExit) as e:
        main(["twin", "--seq", "04", "--out", str(tmp_path), "--frames", "0:30:15"])
    assert e.value.code == 0
    out = capsys.readouterr().out
    assert "twin 04 written to" in out and "roadgraph.json" in out and "points/scan" in out
    assert sorted(p.name for p in (tmp_path / "sequences/04/velodyne").iterdir()) == ["000000.bin", "000015.bin"]


def test_cli_refuses_bad_options(tmp_path, capsys):
    from kitti_lang.cli import main

    for argv, msg in ((["twin", "--seq", "22", "--out", str(tmp_path)], "digital twins exist for KITTI 00-21"),
                      (["town", "--out", str(tmp_path)], "exactly one of --name"),
                      (["town", "--name", "nowhere", "--out", str(tmp_path)], "no town 'nowhere'"),
                      (["twin", "--seq", "04", "--out", str(tmp_path), "--frames", "5:1"], "selects no frame")):
        with pytest.raises(SystemExit) as e:
            main(argv)
        assert e.value.code == 1
        assert msg in capsys.readouterr().err
