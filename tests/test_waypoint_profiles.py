"""Waypoint worlds under a realism profile of their own (``town1@kitti-random``, ``05@kitti``): training on
KITTI-like towns and fine-tuning on KITTI-like twins in one command, selection on clean and KITTI-like
validation worlds with the gate against the shipped network, and reports with KITTI-like rows beside clean
ones (issue 13 parts 3-4)."""

from __future__ import annotations

import json
import types
from pathlib import Path

import pytest

from kitti_lang.config import split_world, world_role
from kitti_lang.errors import ConfigError


def test_world_names_carry_a_profile_and_keep_their_role():
    assert split_world("04@kitti") == ("04", "kitti")
    assert split_world("town1-seed13@kitti-random") == ("town1-seed13", "kitti-random")
    assert split_world("town1") == ("town1", None)
    assert world_role("00@kitti") == "test" and world_role("09@kitti") == "validation"
    assert world_role("town1-seed13@kitti-random") == "train" and world_role("05@kitti") == "finetune"
    for bad in ("@kitti", "04@"):
        with pytest.raises(ConfigError, match="expected NAME or NAME@PROFILE"):
            split_world(bad)


def test_training_and_selection_refuse_held_out_worlds_under_any_profile(tmp_path):
    from kitti_lang.cli import _register, app
    from kitti_lang.waypoint.pipeline import check_training_worlds
    from kitti_lang.waypoint.select import check_selection_worlds
    from typer.testing import CliRunner

    check_training_worlds(["town1@kitti-random", "town1-seed25@kitti-random", "05@kitti", "06@clean"])
    check_selection_worlds(["04", "04@kitti", "town1-seed7@kitti"])
    for bad, words in (("00@kitti", "00@kitti is a test world"), ("town2@kitti-random", "town2@kitti-random is a test"),
                       ("09@kitti", "09@kitti is a validation world"),
                       ("05@kitty", "world '05@kitty': unknown realism profile 'kitty'")):
        with pytest.raises(ConfigError, match=words):
            check_training_worlds(["town1", bad])
    with pytest.raises(ConfigError, match="03@kitti is a test world"):
        check_selection_worlds(["04@kitti", "03@kitti"])
    _register()
    r = CliRunner().invoke(app, ["train", "wgn", "--model", "cnn-d", "--worlds", "town1@kitti-random",
                                 "--finetune", "05@kitti,01@kitti", "--out", str(tmp_path / "ck")])
    assert r.exit_code == 1 and "--finetune: 01@kitti is a test world" in r.output
    r = CliRunner().invoke(app, ["wgn", "eval", "--select", "--worlds", "04,02@kitti", "--out", str(tmp_path / "e.json")])
    assert r.exit_code == 1 and "02@kitti is a test world" in r.output
    assert not (tmp_path / "ck").exists() and not (tmp_path / "e.json").exists()


def test_open_world_builds_each_world_under_its_own_profile(monkeypatch, tmp_path):
    """The suffix reaches open_sequence as the profile; the world's name (and so its datasets' names and cache
    keys) says the profile, except for clean worlds, whose names and keys are those from before profiles."""
    import kitti_lang.mapdb as mapdb
    import kitti_lang.sources as sources
    import kitti_lang.truth.roadgraph as roadgraph
    from kitti_lang.waypoint.dataset import dataset_key, open_world
    from kitti_lang.waypoint.settings import LabelSettings, SamplingSettings
    from kitti_lang.bev import BevSpec

    asked = []

    def open_sequence(seq, progress=None, profile=None):
        asked.append((seq, profile))
        name = profile or "clean"  # the environment's profile here (conftest clears $KITTI_LANG_PROFILE)
        info = types.SimpleNamespace(kind="town", root=tmp_path / name, seq=seq, profile=name,
                                     as_dict=lambda: {"kind": "town", "profile": name})
        return None, info

    graph = types.SimpleNamespace(summary=lambda: {"roads": 1})
    monkeypatch.setattr(sources, "open_sequence", open_sequence)
    monkeypatch.setattr(roadgraph, "load_road_graph", lambda seq: graph)
    monkeypatch.setattr(mapdb.MapDB, "for_sequence", classmethod(lambda cls, seq, info, **kw: types.SimpleNamespace(
        path=info.root / "db", meta={"key": info.profile}, bev=None, occupancy=None)))
    w_rand, w_clean, w_default = open_world("town1@kitti-random"), open_world("town1@clean"), open_world("town1")
    assert asked == [("town1", "kitti-random"), ("town1", "clean"), ("town1", None)]
    assert (w_rand.name, w_clean.name, w_default.name) == ("town1@kitti-random", "town1", "town1")
    monkeypatch.setattr("kitti_lang.waypoint.dataset.skewed_lanes", lambda *a: __import__("numpy").zeros(0, bool))
    monkeypatch.setattr("kitti_lang.waypoint.dataset._lanes", lambda g: ([], []))
    keys = {w.name: dataset_key(w, 10, SamplingSettings(), LabelSettings(), BevSpec(), 0, None, True)
            for w in (w_rand, w_clean)}
    assert len(set(keys.values())) == 2
    assert dataset_key(w_default, 10, SamplingSettings(), LabelSettings(), BevSpec(), 0, None, True) == keys["town1"]
    with pytest.raises(ConfigError, match="unknown realism profile 'noisy'"):
        open_world("town1@noisy")


def _model(clean_dec, kitti_dec):
    def rows(dec):
        return {"by_yaw_decision": {0: (dec, 1.0, 100), 60: (dec, 1.0, 100)},
                "by_yaw_all": {0: (dec, 1.0, 200), 60: (dec, 1.0, 200)}}

    return {"worlds": {"09": rows(clean_dec), "09@kitti": rows(kitti_dec)}}


def test_the_gate_keeps_the_incumbent_unless_a_candidate_matches_it_on_clean_worlds():
    from kitti_lang.waypoint.select import select

    res = {"worlds": ["09", "09@kitti"],
           "models": {"shipped": _model(99.0, 80.0), "new": _model(98.0, 95.0), "same": _model(99.01, 90.0)}}
    plain = select(res)
    assert plain["ranking"] == ["new", "same", "shipped"] and plain["chosen"] == "new"
    gated = select(res, incumbent="shipped")
    assert gated["gate_worlds"] == ["09"] and gated["eligible"] == ["same", "shipped"]
    assert gated["chosen"] == "same" and gated["gate_scores"]["new"] == pytest.approx(98.0)
    worse = select({**res, "models": {"shipped": _model(99.0, 80.0), "new": _model(98.0, 95.0)}}, incumbent="shipped")
    assert worse["chosen"] == "shipped" and worse["ranking"][0] == "new"
    with pytest.raises(ConfigError, match="--incumbent gone: not among the evaluated models"):
        select(res, incumbent="gone")
    with pytest.raises(ConfigError, match="every selection world has a realism profile"):
        select({"worlds": ["09@kitti"], "models": {"a": {"worlds": {"09@kitti": _model(1, 1)["worlds"]["09@kitti"]}}}},
               incumbent="a")


def test_selection_record_keeps_the_incumbents_history(tmp_path):
    from kitti_lang.waypoint.select import select, selection_record

    old, new = tmp_path / "old", tmp_path / "new"
    old.mkdir()
    new.mkdir()
    (old / "selection.json").write_text(json.dumps({"worlds": ["town2", "00"], "protocol_ok": False, "note": "x"}))
    preds = {"shipped": types.SimpleNamespace(path=old, record={"command": "kitti-lang train wgn a"}),
             "new": types.SimpleNamespace(path=new, record={"command": "kitti-lang train wgn b",
                                                            "init": {"record": {"command": "kitti-lang train wgn c"}}})}
    for models, chosen, ok in (({"shipped": _model(99.0, 80.0), "new": _model(98.0, 95.0)}, "shipped", False),
                               ({"shipped": _model(99.0, 80.0), "new": _model(99.0, 95.0)}, "new", True)):
        res = {"worlds": ["09", "09@kitti"], "models": models, "command": "kitti-lang wgn eval --select",
               "git_commit": "abc"}
        res["selection"] = select(res, incumbent="shipped")
        rec = selection_record(res, preds, Path("outputs/wgn/select.json"))
        assert rec["chosen"] == chosen and rec["protocol_ok"] is ok and rec["worlds"] == ["09", "09@kitti"]
        assert rec["candidates"]["new"]["base_command"] == "kitti-lang train wgn c"
        assert (rec["previous"] or {}).get("protocol_ok", True) is ok


def test_wgn_report_puts_kitti_like_rows_beside_clean_ones(tmp_path):
    from kitti_lang.eval.wgn_report import _groups, _group_tables
    from kitti_lang.eval.protocol import caption

    res = {"worlds": ["town2", "00", "01", "town2@kitti", "00@kitti", "01@kitti"]}
    groups = _groups(res)
    assert [g for g, _ in groups] == ["town2", "twins 00, 01"]
    assert groups[1][1] == [("clean", ["00", "01"]), ("kitti", ["00@kitti", "01@kitti"])]

    def table(acc):
        return {"by_yaw_decision": {"0": [acc, 1.0, 10]}, "by_yaw_in_junction": {"0": [acc, 1.0, 10]},
                "by_yaw_all": {"0": [acc, 1.0, 10]}, "by_token_decision_0": {"L": [acc, 1.0, 10]},
                "by_token_decision_60": {}}

    models = {"cnn-d": {"worlds": {"00": table(100.0), "01": table(90.0), "00@kitti": table(80.0), "01@kitti": table(60.0)}}}
    text = "\n".join(_group_tables(models, ["cnn-d"], *groups[1], [0], caption))
    assert "realism profile clean, kitti" in text
    assert "| CNN-D (WGN) — clean | 95.0 |" in text and "| CNN-D (WGN) — kitti | 70.0 |" in text
    assert text.index("— clean | 95.0") < text.index("— kitti | 70.0") < text.index("paper CNN-D, real KITTI")


# ---- report pages with rows of several profiles (sweep / benchmark / replay-report --profiles) ----------------

def test_parse_profiles_and_under_profile(monkeypatch):
    import os

    from kitti_lang.eval.profiles import parse_profiles, profiled_name, under_profile

    monkeypatch.delenv("KITTI_LANG_PROFILE", raising=False)
    assert parse_profiles("") == ["clean"] and parse_profiles("clean, kitti") == ["clean", "kitti"]
    # the commands that drive only the digital twins (sweep, replay-report) default to sequences.yaml twin_profile,
    # as `replay --seq` does
    assert parse_profiles("", kind="twin") == ["kitti"]
    with pytest.raises(ConfigError, match="unknown realism profile 'kiti'"):
        parse_profiles("clean,kiti")
    with pytest.raises(ConfigError, match="given more than once"):
        parse_profiles("kitti,kitti")
    with under_profile("kitti"):
        assert os.environ["KITTI_LANG_PROFILE"] == "kitti" and parse_profiles(None) == ["kitti"]
    assert "KITTI_LANG_PROFILE" not in os.environ
    assert profiled_name("00", "kitti") == "00@kitti" and profiled_name("00", "clean") == "00"


def test_world_caches_of_the_benchmark_and_replay_key_on_the_profile(monkeypatch):
    """A run per profile in one process (jobs 1) must not reuse the previous profile's world."""
    import kitti_lang.eval.benchmark as bench
    import kitti_lang.eval.select_replay as sr
    import kitti_lang.mapdb as mapdb
    import kitti_lang.sources as sources
    import kitti_lang.truth.roadgraph as roadgraph
    from kitti_lang.eval.profiles import under_profile

    asked = []
    monkeypatch.setattr(sources, "open_sequence", lambda name, profile=None, **kw: (
        asked.append((name, profile)) or types.SimpleNamespace(root=Path("/x"), seq=name), profile))
    monkeypatch.setattr(mapdb.MapDB, "for_sequence", classmethod(lambda cls, sq, info, **kw: info))
    monkeypatch.setattr(roadgraph, "load_road_graph", lambda seq: None)
    bench._world_under.cache_clear()
    sr._world_under.cache_clear()
    for prof in ("clean", "kitti", "clean"):
        with under_profile(prof):
            assert bench._world("town9")[0] == prof and sr._world("09")[2] == prof
    assert asked == [("town9", "clean"), ("09", "clean"), ("town9", "kitti"), ("09", "kitti")]
    with under_profile("clean"):  # select-replay's NAME@PROFILE worlds: the named profile, whatever is active
        assert sr._world("09@kitti")[2] == "kitti" and sr._world("10@clean")[2] == "clean"
    assert asked[-2:] == [("09", "kitti"), ("10", "clean")]
    bench._world_under.cache_clear()
    sr._world_under.cache_clear()


def _sweep_rows(profile, acc):
    return [{"seq": "00", "model": "cnn-d", "route": "00-r01", "waypoint": k, "angle": a, "lateral_m": 0.0,
             "correct": k < acc, "profile": profile} for a in (0, 60) for k in range(10)]


def test_table6_and_tables45_put_kitti_like_rows_beside_clean_ones(tmp_path):
    import pandas as pd

    from kitti_lang.eval.report import benchmark_markdown, sweep_markdown, write_summary
    from kitti_lang.eval.sweep import summarise

    df = pd.DataFrame(_sweep_rows("clean", 10) + _sweep_rows("kitti", 7))
    summ = summarise(df)
    assert set(summ["profile"]) == {"clean", "kitti"}
    src = {"00": {"kind": "twin", "root": str(tmp_path)}, "00@kitti": {"kind": "twin", "root": str(tmp_path)}}
    text = sweep_markdown(summ, "kitti-lang sweep --profiles clean,kitti", {}, src, {"00": 1})
    assert "| cnn-d (Ours (CNN-D)) — clean | 100.0" in text and "| cnn-d (Ours (CNN-D)) — kitti | 70.0" in text
    assert "twins of KITTI 00, 00@kitti (test)" in text and "**clean**, **kitti**" in text
    assert "realism profile clean, kitti" in text and "| +0.0 m — kitti | 70.0 | 70.0 |" in text
    rows = [{"town": "town2", "model": "cnn-d", "route": f"r{k}", "turns": 1, "success": k < ok, "failure": "" if k < ok
             else "wrong turn", "gt_tokens": "L", "waypoints": "0/1", "nle_exact": True, "profile": prof}
            for prof, ok in (("clean", 4), ("kitti", 2)) for k in range(4)]
    bdf = pd.DataFrame(rows)
    btext = benchmark_markdown(bdf, "kitti-lang benchmark --profiles clean,kitti", {},
                               {"town2": {"kind": "town", "root": str(tmp_path)}, "town2@kitti": {"kind": "town", "root": str(tmp_path)}})
    assert "| cnn-d (Ours (CNN-D)) — clean | 4/4 |" in btext and "| cnn-d (Ours (CNN-D)) — kitti | 2/4 |" in btext
    assert "Failure reasons (kitti): cnn-d: wrong turn ×2" in btext and "towns town2, town2@kitti (test)" in btext
    df.to_csv(tmp_path / "table6.csv", index=False)
    bdf.to_csv(tmp_path / "tables4-5.csv", index=False)
    summary = write_summary(tmp_path).read_text()
    assert "| cnn-d — kitti | 70.0 | 70.0 |" in summary and "| town2 (test) | cnn-d — kitti | 2/4 |" in summary


def test_replay_page_names_the_profile_of_each_row(tmp_path):
    from kitti_lang.eval.replay_report import write_replay_report

    def res(prof, ok):
        return {"worlds": ["00", "01"], "model": "cnn-d", "profile": prof, "seconds": 1.0,
                "rows": [{"world": w, "route": f"{w}-r01", "turns": 1, "success": ok, "failure": "" if ok else "off road",
                          "steps": 5} for w in ("00", "01")]}

    text = write_replay_report([res("clean", True), res("kitti", False)], tmp_path / "r.md", "kitti-lang replay-report",
                               "abc").read_text()
    assert "| cnn-d — clean | 1/1 | 1/1 | 2/2 |" in text and "| cnn-d — kitti | 0/1 | 0/1 | 0/2 |" in text
    assert "twins of KITTI 00, 01, 00@kitti, 01@kitti (test)" in text and "## cnn-d — kitti: every route" in text
