"""kitti_lang.eval on its own: the sweep's decision points, perturbations, map conditions and summaries, and the
page writers (Table VI, its realism axes, reports/wgn.md), on small hand-made inputs with known answers."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from kitti_lang.eval.paper import PAPER_TABLE_VI
from kitti_lang.eval.report import axes_markdown, how_made, sweep_markdown
from kitti_lang.eval.stats import pct_ci, wilson_interval
from kitti_lang.eval.sweep import (DecisionPoint, MapCondition, SweepSettings, decision_points, map_conditions,
                                   perturbed, split_conditions, summarise, summarise_conditions)
from kitti_lang.eval.wgn_report import write_report
from kitti_lang.language.tokens import TOKENS


# ---- statistics ---------------------------------------------------------------------------------------------
def test_wilson_interval_known_values():
    lo, hi = wilson_interval(8, 10)
    assert lo == pytest.approx(0.4902, abs=1e-4) and hi == pytest.approx(0.9433, abs=1e-4)
    assert wilson_interval(10, 10)[1] == pytest.approx(1.0) and wilson_interval(0, 10)[0] == pytest.approx(0.0)
    assert all(math.isnan(v) for v in wilson_interval(0, 0))
    assert pct_ci(8, 10) == "80.0 [49.0, 94.3]" and pct_ci(0, 0) == "n/a"


# ---- the sweep ------------------------------------------------------------------------------------------------
def _straight_drive(n: int = 101, step_m: float = 1.0, yaw: float = 0.0) -> np.ndarray:
    """velo2world of a drive along the heading ``yaw``, one frame every ``step_m``."""
    T = np.tile(np.eye(4), (n, 1, 1))
    c, s = math.cos(yaw), math.sin(yaw)
    T[:, 0, 0], T[:, 0, 1], T[:, 1, 0], T[:, 1, 1] = c, -s, s, c
    T[:, 0, 3] = np.arange(n) * step_m * c
    T[:, 1, 3] = np.arange(n) * step_m * s
    return T


def _annotations(frame: int, token: str = "L", junction: int = 7):
    wps = [SimpleNamespace(token=None, junction=None, frame=0),
           SimpleNamespace(token=token, junction=junction, frame=frame),
           SimpleNamespace(token=None, junction=None, frame=100)]
    return SimpleNamespace(routes=[SimpleNamespace(id="00-r01", start_frame=0, end_frame=100, waypoints=wps)])


def test_decision_points_lie_before_the_junction_within_the_range():
    v2w = _straight_drive()
    graph = SimpleNamespace(nodes={7: SimpleNamespace(xy=np.array([60.0, 0.0]))})
    st = SweepSettings(seqs=["00"], seeds=5, before_m=(8.0, 18.0))
    pts = decision_points("00", _annotations(frame=70), v2w, graph, st)
    assert len(pts) == 5 and {p.seed for p in pts} == set(range(5))
    for p in pts:
        assert p.token == "L" and p.junction == 7 and p.index == 1
        assert 8.0 - 1.0 <= 60.0 - p.x <= 18.0 + 1e-9  # placed on a recorded frame: at most one frame short
        assert p.before_m == pytest.approx(60.0 - p.x) and p.frame == int(round(p.x))
    again = decision_points("00", _annotations(frame=70), v2w, graph, st)
    assert again == pts  # placements are fixed by the seed, the sequence, the route and the waypoint
    other = decision_points("00", _annotations(frame=70), v2w, graph, st.model_copy(update={"seed": 1}))
    assert [p.x for p in other] != [p.x for p in pts]


def test_a_waypoint_without_token_or_junction_is_no_decision_point():
    v2w = _straight_drive()
    graph = SimpleNamespace(nodes={})
    ann = _annotations(frame=70)
    ann.routes[0].waypoints[1].junction = None
    assert decision_points("00", ann, v2w, graph, SweepSettings(seqs=["00"])) == []


def test_perturbed_offsets_to_the_left_and_turns_the_heading():
    dp = DecisionPoint("00", "r", 1, "L", 7, 10.0, 5.0, math.pi / 2, 12.0, 0)  # heading +y: left is -x
    x, y, yaw = perturbed(dp, 30.0, 1.5)
    assert (x, y) == pytest.approx((8.5, 5.0)) and yaw == pytest.approx(math.pi / 2 + math.radians(30))


def test_map_conditions_clean_first_each_value_once():
    st = SweepSettings(label_noise=[0.1, 0.1], map_every=[4], map_poses=["kiss-icp"])
    conds = map_conditions(st)
    assert conds[0] == MapCondition() and conds[0].is_clean and conds[0].name == "clean map"
    assert [c.name for c in conds[1:]] == ["label noise 0.1", "every 4 scans", "kiss-icp poses"]
    with pytest.raises(ValueError, match="map_every"):
        SweepSettings(map_every=[1])
    with pytest.raises(ValueError, match="label noise"):
        SweepSettings(label_noise=[0.0])


def _rows(model: str, angle: float, correct: list[bool], lateral: float = 0.0, **extra) -> list[dict]:
    return [{"model": model, "angle": angle, "lateral_m": lateral, "correct": c, **extra} for c in correct]


def test_summarise_pools_signs_offsets_and_placements_with_wilson_intervals():
    df = pd.DataFrame(_rows("cnn-d", 0, [True] * 4 + [False], 0.0) + _rows("cnn-d", 0, [True] * 4 + [False], 1.5)
                      + _rows("cnn-d", 30, [True, False, False, False, False], 0.0))
    s = summarise(df)
    pooled = s[s["lateral_m"].isna()].set_index("angle")
    assert pooled.loc[0, "n"] == 10 and pooled.loc[0, "acc"] == pytest.approx(80.0)
    lo, hi = wilson_interval(8, 10)
    assert (pooled.loc[0, "lo"], pooled.loc[0, "hi"]) == pytest.approx((100 * lo, 100 * hi))
    assert pooled.loc[30, "acc"] == pytest.approx(20.0)
    per_offset = s[s["lateral_m"].notna()]
    assert sorted(per_offset["lateral_m"]) == [0.0, 0.0, 1.5] and set(per_offset["n"]) == {5}


def test_split_conditions_gives_the_clean_rows_as_without_axes():
    plain = pd.DataFrame(_rows("cnn-d", 0, [True, False]))
    assert split_conditions(plain)[0] is plain and split_conditions(plain)[1] is None
    cols = {"map": None, "map_poses": "gt", "map_every": 1, "label_noise": 0.0}
    noisy = {"map": "label noise 0.1", "map_poses": "gt", "map_every": 1, "label_noise": 0.1}
    df = pd.DataFrame(_rows("cnn-d", 0, [True, False], **cols) + _rows("cnn-d", 0, [False, False, True], **noisy))
    clean, axes = split_conditions(df)
    pd.testing.assert_frame_equal(clean, plain)
    assert len(axes) == 3 and set(axes["map"]) == {"label noise 0.1"}
    sc = summarise_conditions(clean, axes)
    assert list(sc["map"]) == ["clean map", "label noise 0.1"]
    assert list(sc["acc"]) == pytest.approx([50.0, 100 / 3])


# ---- the page writers ---------------------------------------------------------------------------------------
SOURCES = {"00": {"kind": "twin", "root": "/nowhere/twins/00"}}


def test_how_made_names_command_settings_and_data():
    text = how_made("kitti-lang sweep --seqs 00", {"seed": 3}, SOURCES)
    assert text.startswith("## How this was made")
    assert "`kitti-lang sweep --seqs 00`" in text and '"seed": 3' in text and "00: twin" in text


def test_sweep_markdown_rows_and_the_papers_row():
    df = pd.DataFrame(_rows("cnn-d", 0, [True] * 3 + [False]) + _rows("cnn-d", 30, [True, False])
                      + _rows("ed", 0, [False, False]) + _rows("ed", 30, [True, True]))
    text = sweep_markdown(summarise(df), "kitti-lang sweep", {}, SOURCES, {"00": 2})
    lines = text.splitlines()
    paper = next(ln for ln in lines if ln.startswith("| paper CNN-D"))
    assert paper.endswith(f"| {PAPER_TABLE_VI[0]:.1f} | {PAPER_TABLE_VI[30]:.1f} |")
    cnnd = next(ln for ln in lines if ln.startswith("| cnn-d (Ours (CNN-D))"))
    lo, hi = wilson_interval(3, 4)
    assert f"75.0 [{100 * lo:.1f}, {100 * hi:.1f}] (n=4)" in cnnd and "50.0" in cnnd
    assert next(ln for ln in lines if ln.startswith("| ed (Baseline 2)")).split(" | ")[1].startswith("0.0 ")
    assert "| +0.0 m | 75.0 | 50.0 |" in lines  # the lateral table (CNN-D only)
    assert "## How this was made" in text


def test_axes_markdown_puts_the_clean_map_first():
    clean = pd.DataFrame(_rows("cnn-d", 0, [True, True]))
    axes = pd.DataFrame(_rows("cnn-d", 0, [True, False], map="every 4 scans"))
    text = axes_markdown(summarise_conditions(clean, axes), "kitti-lang sweep --map-every 4", {}, SOURCES,
                         {"every 4 scans": "a map from every 4th scan"})
    rows = [ln for ln in text.splitlines() if ln.startswith("| ") and "cnn-d" in ln.lower()]
    assert rows[0].startswith("| paper (KITTI) | CNN-D | 100.0")
    assert rows[1].startswith("| clean map | cnn-d | 100.0") and rows[2].startswith("| every 4 scans | cnn-d | 50.0")
    assert "- every 4 scans: a map from every 4th scan" in text


def _wgn_results() -> dict:
    """One `wgn eval` result: cnn-d on town2 (a town) with two worlds' worth of pooled counts."""
    def world(acc0, n0):
        tok = {t: [100.0, 1.5, 2] for t in TOKENS}
        return {"by_yaw_decision": {"0": [acc0, 2.0, n0], "30": [50.0, 4.0, 4]},
                "by_yaw_all": {"0": [acc0, 1.0, n0], "30": [50.0, 3.0, 4]},
                "by_token_decision_0": tok, "by_token_decision_60": tok,
                "scene": {"junction": 0.9, "left": 0.8, "straight": 0.7, "right": 0.6, "traffic_light": 0.5,
                          "dist_err_m": 1.25, "samples": 40}}
    return {"worlds": ["town2"], "base_poses_per_world": 20, "yaws_deg": [0, 30], "seed": 0,
            "command": "kitti-lang wgn eval --worlds town2", "title": "Test worlds",
            "models": {"cnn-d": {"checkpoint": "shipped/cnn-d", "worlds": {"town2": world(75.0, 8)},
                                 "record": {"command": "kitti-lang train wgn", "data": [], "git_commit": "abc"}}}}


def test_wgn_report_tables_bench_and_kept_notes(tmp_path):
    path = tmp_path / "wgn.md"
    bench = {"command": "python benchmarks/bench_wgn.py", "machine": "test", "threads": 1, "runs": 5,
             "models": {"cnn-d": {"min_ms": 1.0, "median_ms": 2.0, "p90_ms": 3.0, "tokens8_median_ms": 9.5}}}
    write_report([_wgn_results()], path, bench=bench)
    text = path.read_text()
    assert "# Test worlds" in text and "`kitti-lang wgn eval --worlds town2`" in text
    assert "| CNN-D (WGN) | 75.0 | 50.0 |" in text  # decision cases per yaw
    assert "| _pairs per column_ | 8 | 4 |" in text
    assert f"| paper CNN-D, real KITTI (Table VI) | {PAPER_TABLE_VI[0]:.1f} | {PAPER_TABLE_VI[30]:.1f} |" in text
    assert "| CNN-D (WGN) | town2 | 90.0 | 80.0 | 70.0 | 60.0 | 50.0 | 1.25 | 40 |" in text  # scene head
    assert "| CNN-D (WGN) | 1.00 | 2.00 | 3.00 | 9.50 |" in text  # the benchmark
    # the hand-written notes survive a regeneration; the tables are made again
    path.write_text(text.replace("_(analysis to be written)_", "our analysis"))
    write_report([_wgn_results()], path)
    again = path.read_text()
    assert "our analysis" in again and "## Inference time (CPU)" not in again
