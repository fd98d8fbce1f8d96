"""Twins of KITTI 11-21: built from the bundled SemanticKITTI (SuMa) poses, which are not ground truth, and every
output says so; their annotations were made on those poses; sequences.yaml gives them a role that is not test."""

from __future__ import annotations

import hashlib
import json

import numpy as np
import pytest

from kitti_lang.config import bundled_kitti_dir, load_sequences, world_role
from kitti_lang.data.kitti import KittiSequence, read_calib, read_poses
from kitti_lang.frames import cam2world_to_velo2world
from kitti_lang.synth.build import build_twin, twin_pose_note, twin_pose_source
from kitti_lang.synth.twin import TwinSettings, twin_road_graph

from .conftest import SHARED_KITTI

SEQS = [f"{i:02d}" for i in range(11, 22)]


def _suma_velo2world(seq: str) -> np.ndarray:
    b = bundled_kitti_dir() / "sequences" / seq
    return cam2world_to_velo2world(read_poses(b / "semantickitti_poses.txt"), read_calib(b / "calib.txt")["Tr"])


def test_bundled_files_are_byte_copies_and_sequences_yaml_lists_them():
    seqs = load_sequences()
    for seq in SEQS:
        for name in ("calib.txt", "times.txt", "semantickitti_poses.txt"):
            ours = (bundled_kitti_dir() / "sequences" / seq / name).read_bytes()
            assert hashlib.md5(ours).digest() == hashlib.md5((SHARED_KITTI / "sequences" / seq / name).read_bytes()).digest()
        n = len((bundled_kitti_dir() / "sequences" / seq / "times.txt").read_text().split())
        assert seqs.kitti[seq].frames == n
        assert world_role(seq, seqs) in ("validation", "available")  # never test
        assert not (bundled_kitti_dir() / "poses" / f"{seq}.txt").exists()  # KITTI has no ground truth for 11-21
        assert twin_pose_source(seq) == "semantickitti" and "NOT ground truth" in twin_pose_note(seq)
    assert twin_pose_source("10") == "gt" and twin_pose_note("10") == ""


@pytest.mark.parametrize("seq", ["14", "17"])
def test_twin_roads_follow_the_suma_drive(seq):
    V = _suma_velo2world(seq)
    g = twin_road_graph(V, TwinSettings(), 0, {"seq": seq})
    near = g.nearest_road(V[:, :2, 3])
    assert np.median(near.offset) == pytest.approx(-TwinSettings().lane_width / 2, abs=0.4)  # right-hand lane
    half = np.array([g.roads[int(r)].width / 2 for r in near.road])
    assert np.mean(near.distance < half + 0.5) > 0.9  # the drive cuts corners (inside the junction areas)
    assert g.summary()["junctions"] >= 3


@pytest.fixture(scope="module")
def twin17(tmp_path_factory):
    """Twin 17 with two scans (frames 0 and 10)."""
    root = tmp_path_factory.mktemp("twin17")
    rep = build_twin("17", root, slice(0, 20, 10), workers=1)
    assert rep.frames_written == [0, 10]
    return root


def test_written_twin_replays_the_suma_poses_and_says_they_are_not_ground_truth(twin17):
    tmp_path = twin17
    b = bundled_kitti_dir() / "sequences" / "17"
    assert (tmp_path / "poses" / "17.txt").read_bytes() == (b / "semantickitti_poses.txt").read_bytes()
    info = json.loads((tmp_path / "sequences" / "17" / "synth.json").read_text())
    assert info["poses"]["source"] == "semantickitti" and "NOT ground truth" in info["poses"]["note"]
    graph = json.loads((tmp_path / "sequences" / "17" / "roadgraph.json").read_text())
    assert "NOT ground truth" in graph["meta"]["note"]
    seq = KittiSequence(tmp_path, "17", allow_bundled=False)
    assert np.allclose(seq.velo2world("gt"), _suma_velo2world("17"))


def test_source_note_of_a_twin_11_21_says_not_ground_truth(monkeypatch, tmp_path, twin17):
    import kitti_lang.synth.build as build
    from kitti_lang.sources import open_sequence

    def small_twin(seq, progress=None, profile=None):  # the default twin casts 50 scans: 2 are enough here
        assert seq == "17" and profile == "clean"
        return twin17

    monkeypatch.setattr(build, "ensure_twin", small_twin)
    monkeypatch.setenv("KITTI_ROOT", str(tmp_path / "nothing-here"))
    _, info = open_sequence("17")
    assert info.kind == "twin" and "SuMa" in info.describe() and "NOT ground truth" in info.as_dict()["note"]


@pytest.mark.parametrize("seq", SEQS)
def test_annotations_were_made_on_the_suma_poses(seq):
    from kitti_lang.replay.annotations import load_annotations

    ann = load_annotations(seq)
    assert ann.routes and ann.made_by["poses"] == "semantickitti" and "NOT ground truth" in ann.made_by["note"]
    xy = _suma_velo2world(seq)[:, :2, 3]
    for r in ann.routes:
        assert 0 <= r.start_frame < r.end_frame < len(xy)
        for w in r.waypoints:
            assert np.hypot(w.x - xy[w.frame, 0], w.y - xy[w.frame, 1]) < 0.05


def test_cli_builds_several_twins_like_one_at_a_time(tmp_path, capsys, twin17):
    from kitti_lang.cli import main
    from kitti_lang.cli.evaluate import sweep_seqs

    with pytest.raises(SystemExit) as e:
        main(["twin", "--seq", "14,17", "--out", str(tmp_path / "both"), "--frames", "0:20:10"])
    assert e.value.code == 0
    assert "built 2 twins: 14, 17" in capsys.readouterr().out
    for f in ("velodyne/000010.bin", "labels/000010.label", "roadgraph.json"):
        assert (tmp_path / "both/sequences/17" / f).read_bytes() == (twin17 / "sequences/17" / f).read_bytes()
    assert (tmp_path / "both/sequences/14/velodyne/000010.bin").is_file()
    assert sweep_seqs("all") == [f"{i:02d}" for i in range(22)]


def test_rule_parser_reads_every_annotated_instruction_of_11_21():
    from kitti_lang.language.encode import NaturalLanguageEncoder
    from kitti_lang.replay.annotations import load_annotations

    enc = NaturalLanguageEncoder.load(engine="rules")
    for seq in SEQS:
        for r in load_annotations(seq).routes:
            assert list(enc.encode(r.instruction)) == r.encoding, (seq, r.id, r.instruction)
