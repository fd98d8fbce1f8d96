"""What a replay writes and prints: steps.csv / results.csv columns, summary.json times, the results table in a
pipe, and `kitti-lang view` (finding a run's recording, serving it on the loopback interface)."""

from __future__ import annotations

import io
import json
import socket
import time
import urllib.request
from datetime import datetime

import numpy as np
import pandas as pd
import pytest
from rich.console import Console

from kitti_lang.replay.loop import EpisodeResult, ReplaySettings
from kitti_lang.replay.run import RESULT_COLUMNS, STEP_COLUMNS, ReplayRequest, write_outputs
from kitti_lang.sources import SourceInfo
from kitti_lang.viz import VizError, find_recording

INSTRUCTION = ("Okay, turn left at the next junction, then turn right at the third opportunity, after that take the "
               "second right. Stop after the turn.")


def _record(step: int, route_step: int, failure: str = "") -> dict:
    return {"step": step, "route_step": route_step, "x_world_m": 1.0 * route_step, "y_world_m": 0.5, "yaw_world_rad": 0.1,
            "token": "L", "tokens_consumed": 0, "wp_x_ego_m": 12.0, "wp_y_ego_m": 0.3, "plan_status": "exact",
            "plan_reason": "", "plan_len_m": 12.1, "ms_bev": 1.0, "ms_wgn": 2.0, "ms_plan": 3.0, "plan_notes": "",
            "scene_junction_ahead": 0.1, "failure": failure, "gt_waypoints_passed": 0, "dist_to_route_m": 0.2}


def _results() -> list[EpisodeResult]:
    ok = EpisodeResult("00-r03", INSTRUCTION, ["L", "NR", "NR", "R", "NR", "R"], True, "", 3, 6.0, 7, 7, 5,
                       np.zeros((4, 3)), ["L", "NR", "NR", "R", "NR", "R"],
                       [_record(1, 1), _record(2, 2), _record(3, 3)])
    bad = EpisodeResult("00-r04", "Take the second left.", ["NL", "L"], False, "wrong turn", 2, 4.0, 0, 3, 1,
                        np.ones((3, 3)), ["NL", "L"], [_record(4, 1), _record(5, 2, "wrong turn")])
    return [ok, bad]


def test_outputs_name_units_frames_and_times(tmp_path):
    info = SourceInfo("twin", "00", tmp_path, "cache")
    req = ReplayRequest(seq="00", rerun=str(tmp_path / "rec.rrd"))
    write_outputs(tmp_path, req, ReplaySettings(), info, _results(), started_utc="2026-12-17T07:00:00+00:00")
    steps = pd.read_csv(tmp_path / "steps.csv", keep_default_na=False)
    assert tuple(steps.columns[: len(STEP_COLUMNS) - 1]) == tuple(c for c in STEP_COLUMNS if c != "pointer_event")
    assert list(steps["step"]) == [1, 2, 3, 4, 5] and list(steps["route_step"]) == [1, 2, 3, 1, 2]
    assert list(steps["failure"]) == ["", "", "", "", "wrong turn"]
    results = pd.read_csv(tmp_path / "results.csv", keep_default_na=False)
    assert tuple(results.columns) == RESULT_COLUMNS
    assert list(results["tokens_left"]) == [1, 1] and list(results["tokens_consumed"]) == ["5/6", "1/2"]
    assert list(results["first_step"]) == [1, 4] and list(results["last_step"]) == [3, 5]
    header = (tmp_path / "trajectory_00-r03.csv").read_text().splitlines()[0]
    assert header == "x_world_m,y_world_m,yaw_world_rad"
    summary = json.loads((tmp_path / "summary.json").read_text())
    start, end = (datetime.fromisoformat(summary[k]) for k in ("started_utc", "finished_utc"))
    assert start.utcoffset().total_seconds() == 0 and end >= start
    assert summary["recording"] == str((tmp_path / "rec.rrd").resolve())
    assert summary["results"][0]["tokens_left"] == 1


def test_results_table_in_a_pipe_keeps_words_and_lines_whole():
    from kitti_lang.cli.replay import print_results

    buf = io.StringIO()
    pipe = Console(file=buf, width=80, force_terminal=False)  # what CI logs and `| tee` give rich
    print_results(_results(), "replay of sequence 00 with cnn-d", out=pipe)
    lines = buf.getvalue().splitlines()
    assert len(lines) == 1 + 1 + 2  # title, header, one line per route
    assert lines[2].startswith("00-r03") and lines[2].endswith(INSTRUCTION)
    assert "wrong turn" in lines[3] and "1/2" in lines[3]
    assert lines[1].split()[:3] == ["route", "success", "failure"]


def test_results_table_on_a_terminal_breaks_between_words():
    from kitti_lang.cli.replay import print_results

    buf = io.StringIO()
    term = Console(file=buf, width=120, force_terminal=True, color_system=None)
    print_results(_results(), "replay", out=term)
    text = buf.getvalue()
    words = set((INSTRUCTION + " Take the second left.").replace(",", " ").replace(".", " ").split())
    cells = " ".join(line.split("│")[-2] for line in text.splitlines() if line.count("│") >= 9)
    assert "Okay," in cells and "turn." in cells
    for word in cells.split():
        assert word.strip(",.") in words, f"{word!r}: a word broken across lines"
    assert max(len(line) for line in text.splitlines()) <= 120
    # too narrow for the table: plain columns (nothing cropped, no cut cells), the instruction wrapped between
    # words by us rather than cut mid-word by the terminal ("intersecti/on"), beside the columns or below them
    for width in (70, 90):
        buf = io.StringIO()
        print_results(_results(), "replay", out=Console(file=buf, width=width, force_terminal=True, color_system=None))
        text = buf.getvalue()
        assert "│" not in text, text
        if width == 90:  # the columns fit: every line does (at 70 the columns alone are 72 wide)
            assert max(len(line) for line in text.splitlines()) <= width, text
        assert " ".join(INSTRUCTION.split()) in " ".join(text.split())
        for word in " ".join(text.splitlines()[2:]).split():
            assert word.strip(",.") in words | {"00-r03", "00-r04", "yes", "no", "-", "wrong", "turn", "5/6", "1/2", "instruction"} \
                or word.replace(".", "").isdigit() or word.isupper(), f"{word!r}: a word broken across lines ({width})"


def test_find_recording_from_run_folders(tmp_path):
    rrd = tmp_path / "elsewhere" / "rec.rrd"
    rrd.parent.mkdir()
    rrd.write_bytes(b"x")
    run = tmp_path / "run"
    run.mkdir()
    (run / "summary.json").write_text(json.dumps({"recording": str(rrd)}))
    assert find_recording(run) == rrd and find_recording(rrd) == rrd
    (run / "summary.json").write_text(json.dumps({"recording": None}))
    with pytest.raises(VizError, match="ran without --rerun"):
        find_recording(run)
    (run / "summary.json").write_text(json.dumps({"recording": str(tmp_path / "gone.rrd")}))
    with pytest.raises(VizError, match="does not exist"):
        find_recording(run)
    with pytest.raises(VizError, match="no such recording or run folder"):
        find_recording(tmp_path / "nothing")
    (tmp_path / "notes.txt").write_text("x")
    with pytest.raises(VizError, match="not a rerun recording"):
        find_recording(tmp_path / "notes.txt")


def test_view_native_without_display_says_use_web(tmp_path, monkeypatch, capsys):
    from kitti_lang.cli import main

    rrd = tmp_path / "r.rrd"
    rrd.write_bytes(b"x")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    with pytest.raises(SystemExit) as e:
        main(["view", str(rrd)])
    assert e.value.code == 1 and "--web" in capsys.readouterr().err


def test_web_viewer_serves_on_loopback(tmp_path):
    """`kitti-lang view --web` runs this: rerun's web viewer answers on 127.0.0.1 and the URL names the
    recording's gRPC source on the same interface."""
    from kitti_lang.viz import RerunLogger, WebViewer

    rrd = tmp_path / "tiny.rrd"
    with RerunLogger(rrd) as log:
        log.log_map(np.zeros((3, 3)), np.array([40, 40, 50]))
    with WebViewer(rrd) as server:
        assert server.url.startswith(f"http://127.0.0.1:{server.web_port}/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A"
                                     f"{server.grpc_port}%2Fproxy")
        page = urllib.request.urlopen(f"http://127.0.0.1:{server.web_port}/", timeout=10).read().decode()
        assert "rerun" in page.lower()
        with pytest.raises(VizError, match="already in use"):
            WebViewer(rrd, web_port=server.web_port).start()
    assert server.proc.poll() is not None  # stopped on leaving the block, the rerun binary too:
    time.sleep(0.5)
    for port in (server.web_port, server.grpc_port):
        with socket.socket() as s:
            assert s.connect_ex(("127.0.0.1", port)) != 0, f"port {port} still served after stop()"
