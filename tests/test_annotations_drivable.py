"""Every committed route is drivable as written (each junction passage and each turn of the drive named by a
token); the check finds a turn no token names, a missing skip token and a token at the wrong junction."""

from __future__ import annotations

import pytest
import yaml
from typer.testing import CliRunner

from kitti_lang.cli import _register, app
from kitti_lang.replay.annotations import Route, Waypoint, annotations_dir, load_annotations
from kitti_lang.replay.drivable import check_annotations, check_route, heading_turns, twin_drive

SEQS = sorted(p.stem for p in annotations_dir().glob("*.yaml"))


@pytest.fixture(scope="module")
def drive00():
    return twin_drive("00")


def test_every_committed_route_is_drivable_as_written():
    assert len(SEQS) == 22  # 00-10 and the twins of 11-21 (SuMa poses)
    problems = []
    for seq in SEQS:
        problems += [f"{seq}: {p}" for p in check_annotations(load_annotations(seq))]
    assert problems == []


def _route(rid, start, end, wps, turns):
    return Route(id=rid, start_frame=start, end_frame=end, instruction="test route", encoding=[w.token for w in wps[:-1]],
                 waypoints=wps, turns=turns, length_m=100.0)


def test_a_cut_corner_turn_that_no_token_names_is_found(drive00):
    # the first route of 00 that was committed before the check (00-r04 from frame 2888): it starts before a 125 deg
    # right turn the car cuts 11 m from junction 15, outside its junction disc, so junctions_passed does not list it
    xy, graph = drive00
    turns = heading_turns(xy[2888:3100])
    assert any(d < -90 for _, _, _, d in turns)
    # 00-r04 with the tokens of today's road graph: skips at 63 and 66, left at 16, skip at 68, right at 17
    wps = [Waypoint(frame=f, x=float(xy[f, 0]), y=float(xy[f, 1]), token=t, junction=j)
           for f, t, j in ((2949, "NL", 63), (3060, "NL", 66), (3124, "L", 16), (3186, "NR", 68), (3291, "R", 17))]
    wps.append(Waypoint(frame=3320, x=float(xy[3320, 0]), y=float(xy[3320, 1])))
    r = _route("00-r04", 2888, 3320, wps, 2)
    msgs = [str(p) for p in check_route(r, xy, graph)]
    assert len(msgs) == 1 and "a right turn) beside junction 15" in msgs[0], msgs
    later = _route("00-r04", 3030, 3320, wps[1:], 2)  # starting after that turn, the same tokens are drivable
    assert check_route(later, xy, graph) == []


def test_a_missing_skip_token_and_a_wrong_junction_are_found(drive00):
    xy, graph = drive00
    ann = load_annotations("00")
    r = next(r for r in ann.routes if "NL" in r.encoding and "L" in r.encoding)
    assert check_route(r, xy, graph) == []
    k = r.encoding.index("NL")
    wps = [w for i, w in enumerate(r.waypoints) if i != k]  # forget a skip: the car would turn at that junction
    msgs = [str(p) for p in check_route(_route(r.id, r.start_frame, r.end_frame, wps, r.turns), xy, graph)]
    assert any("straight on, which offers a left" in m and "the car would turn there" in m for m in msgs), msgs
    j = r.encoding.index("L")
    wps = list(r.waypoints)
    wps[j] = wps[j].model_copy(update={"token": "R"})  # the turn the other way
    enc_r = _route(r.id, r.start_frame, r.end_frame, wps, r.turns)
    msgs = [str(p) for p in check_route(enc_r, xy, graph)]
    assert any("token R at junction" in m and "goes left there" in m for m in msgs), msgs


def test_annotate_check_cli_passes_the_committed_files_and_fails_a_bad_one(tmp_path):
    _register()
    runner = CliRunner()
    r = runner.invoke(app, ["annotate", "--check", "--seq", "03"])
    assert r.exit_code == 0, r.output
    assert "4/4 routes drivable as written" in r.output
    raw = yaml.safe_load((annotations_dir() / "00.yaml").read_text())
    route = next(x for x in raw["routes"] if "NL" in x["encoding"])
    k = route["encoding"].index("NL")
    del route["encoding"][k]
    del route["waypoints"][k]
    bad = tmp_path / "00.yaml"
    bad.write_text(yaml.safe_dump(raw))
    r = runner.invoke(app, ["annotate", "--check", "--file", str(bad)])
    assert r.exit_code == 1
    assert "the car would turn there" in r.output and "routes drivable as written" in r.output


def test_a_route_drivable_in_the_clean_twin_only_is_found_under_the_kitti_profile():
    # 00-r03 as committed before the per-profile check: after its NL at junction 53 it went on past junction 55,
    # where the road bears left 33 deg beside a right branch. The clean twin's graph labels that passage straight
    # on, the KITTI-like twin's (drive roads moved and widened) a left turn: no token names it in both worlds.
    old = _route("00-r03", 1514, 2000, [
        Waypoint(frame=1574, x=91.14, y=-3.55, token="L", junction=1),
        Waypoint(frame=1650, x=85.51, y=-65.57, token="NL", junction=2),
        Waypoint(frame=1693, x=65.05, y=-100.55, token="NL", junction=53),
        Waypoint(frame=1976, x=19.14, y=-278.85, token="L", junction=10),
        Waypoint(frame=2000, x=40.76, y=-280.3, token=None, junction=None)], turns=2)
    ann = load_annotations("00").model_copy(update={"routes": [old]})
    assert check_annotations(ann, profiles=("clean",)) == []
    problems = [str(p) for p in check_annotations(ann)]
    assert len(problems) == 1 and "junction 55" in problems[0] and problems[0].endswith("(realism profile kitti)")
