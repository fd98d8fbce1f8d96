"""Reports say what they measure (data kind, realism profile, roles, worlds seen, what the paper column is), and
provenance never names /tmp or a path outside the repository (issue 14)."""

from __future__ import annotations

import json
import re
import shutil


from kitti_lang.eval.protocol import caption, page_header, world_label
from kitti_lang.provenance import portable_command, portable_path, repo_root

MODELS = repo_root() / "kitti_lang" / "resources" / "models"


def test_world_labels_name_kind_and_role():
    assert world_label("00") == "synthetic twin of KITTI 00 (test)"
    assert world_label("09") == "synthetic twin of KITTI 09 (validation)"
    assert world_label("05") == "synthetic twin of KITTI 05 (finetune)"
    assert world_label("town2") == "procedural town town2 (test)"
    assert world_label("town1-seed7") == "procedural town town1-seed7 (validation)"
    assert world_label("00", source_kind="kitti") == "real KITTI 00 (test)"


def test_page_header_and_caption_say_what_is_measured():
    text = "\n".join(page_header(["00", "01", "town2", "town1-seed7"], "a test page",
                                 paper="the paper's CNN-D on real KITTI (Table VI)"))
    for words in ("twins of KITTI 00, 01 (test)", "towns town2 (test)", "towns town1-seed7 (validation)",
                  "Realism profile:** clean", "No real KITTI scan", "Paper column:** the paper's CNN-D on real KITTI",
                  "CNN-D: trained on towns town1", "fine-tuned on twins of KITTI 05, 06, 07 (finetune)", "Commit:"):
        assert words in text, words
    c = caption(["town1", "town2"], paper="CARLA Town1 / Town2")
    assert c.startswith("_Data: synthetic") and "realism profile clean" in c and "CARLA" in c


def test_summary_page_has_the_header_and_captions(tmp_path):
    from kitti_lang.eval.report import write_summary

    for name in ("table6.csv", "tables4-5.csv"):
        shutil.copy(repo_root() / "reports" / name, tmp_path / name)
    text = write_summary(tmp_path).read_text()
    assert text.index("**What this page measures.**") < text.index("## Table VI")
    assert "| paper CNN-D (real KITTI) |" in text
    assert text.count("_Data: synthetic") == 2 and "CARLA Town1 / Town2" in text


def test_summary_shows_the_measured_full_evaluation_time(tmp_path, monkeypatch):
    """The record benchmarks/bench_full_eval.py --record writes beside its page is what summary.md shows."""
    import sys
    from types import SimpleNamespace

    from kitti_lang.eval.report import write_summary

    assert "Full-evaluation time" not in write_summary(tmp_path).read_text()  # no record: no section
    monkeypatch.syspath_prepend(str(repo_root() / "benchmarks"))
    import bench_full_eval

    monkeypatch.setattr(sys, "argv", ["bench_full_eval.py", "--record", "reports/bench-full-eval.md"])
    rows = [{"part": "Table VI", "commands": ["kitti-lang sweep --jobs 2"], "wall_s": 400.0, "cpu_s": 700.0, "load": 1.5},
            {"part": "Tables IV/V", "commands": ["kitti-lang benchmark --jobs 2"], "wall_s": 338.0, "cpu_s": 600.0,
             "load": 2.25}]
    a = SimpleNamespace(jobs=2, executor="local", profiles="", quick=False)
    bench_full_eval.record(tmp_path / "bench-full-eval.md", "the output", "2026-12-17 13:00 UTC", a, rows, True)
    text = write_summary(tmp_path).read_text()
    assert "## Full-evaluation time — [bench-full-eval.md](bench-full-eval.md)" in text
    assert "**12.3 min** on" in text and "load average 1.5-2.2" in text and "target <= 10 min: **NOT met**" in text
    assert "| Tables IV/V | 338.0 | 600.0 | 2.2 |" in text and "Quick run" not in text
    assert "CPU time 1300 s: on 2 free cores no less than 10.8 min" in text
    (tmp_path / "bench-full-eval.json").write_text("{")
    assert "bench-full-eval.json cannot be read" in write_summary(tmp_path).read_text()


def test_portable_paths():
    from kitti_lang.config import cache_dir

    assert portable_path(cache_dir() / "datasets" / "town1-abc") == "cache_dir()/datasets/town1-abc"
    assert portable_path(repo_root() / "kitti_lang" / "resources") == "kitti_lang/resources"
    assert portable_path("/tmp/lead/v8.json") == "<outside>/v8.json"
    assert portable_path("outputs/wgn/a") == "outputs/wgn/a"
    assert portable_command("kitti-lang train wgn --config /tmp/x/v.json --out=outputs/a") == \
        "kitti-lang train wgn --config '<outside>/v.json' --out=outputs/a"


def test_shipped_checkpoints_carry_config_and_selection_and_no_outside_paths():
    bad = re.compile(r'"(/tmp|/root|/home|/work|~)[^"]*"|--\S+ (/tmp|/root|/home|/work)')
    for d in sorted((MODELS / "wgn").iterdir()):
        cfg = json.loads((d / "config.json").read_text())
        assert "settings" in cfg and cfg["settings"]["data"]["worlds"], d
        sel = json.loads((d / "selection.json").read_text())
        assert "worlds" in sel and "note" in sel, d
    for p in MODELS.rglob("*.json"):
        text = p.read_text()
        assert "/tmp" not in text, p
        assert not bad.search(text), (p, bad.search(text).group(0))


def test_shipped_checkpoints_name_only_configs_committed_in_the_repository():
    """A shipped checkpoint's training commands (record.json, and the one it was initialised from) name no file
    outside the checkout (not even as ``<outside>/NAME``), and every --config they name is a committed file whose
    settings are the checkpoint's own config.json, or (for the base step) its base settings."""
    for d in sorted((MODELS / "wgn").iterdir()):
        rec = json.loads((d / "record.json").read_text())
        text = json.dumps(rec)
        assert "<outside>" not in text, d
        cmds = [rec.get("command") or "", (rec.get("init") or {}).get("record", {}).get("command") or "",
                *[c for c in rec.get("reproduce") or [] if not c.startswith("#")]]
        for cmd in cmds:
            m = re.search(r"--config[ =](\S+)", cmd)
            if m:
                cfg = repo_root() / m.group(1)
                assert cfg.is_file(), (d, cmd)
                assert "settings" in json.loads(cfg.read_text()) or "model" in json.loads(cfg.read_text()), cfg
        own = json.loads((d / "config.json").read_text())["settings"]
        m = re.search(r"--config[ =](\S+)", rec.get("command") or "")
        if m:
            given = json.loads((repo_root() / m.group(1)).read_text())
            given = given.get("settings", given)
            assert given["model"] == own["model"] and given.get("finetune") == own.get("finetune"), d


def test_header_says_where_cnn_d_was_first_selected_and_how_it_was_checked_again():
    """The shipped CNN-D was first chosen on test worlds, then compared on validation worlds with one candidate and
    kept: the header says both (from its selection.json), on every page."""
    sel = json.loads((MODELS / "wgn" / "cnn-d" / "selection.json").read_text())
    text = "\n".join(page_header(["00"], "a page"))
    line = next(x for x in text.splitlines() if "CNN-D: trained on" in x)
    assert "**first selected on test worlds** (towns town2 (test); twins of KITTI 00, 01, 02, 03 (test)" in line
    n_other = len(sel["candidates"]) - 1
    assert n_other == 1 and "against one candidate and kept (validation score: shipped 99.51 vs cnn-d-kr-ft 99.44)" in line
    assert "each clean and kitti (20 worlds)" in line and "not clean test numbers" in line
    for base in ("Baseline 2 (ED)", "Baseline 1 (ED, no semantics)"):
        assert f"{base}: trained on towns town1 (train)" in text and "no selection (one candidate, fixed epochs)" in text


def test_header_names_the_protocol_from_sequences_yaml_and_the_page_worlds_seen_in_training():
    from kitti_lang.eval.protocol import protocol_line, seen_on_page

    p = protocol_line()
    assert p.startswith("train = town1 and the towns of seeds 13, 25, 34 (training towns)")
    assert "test = twins of 00, 01, 02, 03, town2 and the towns of seeds 31, 42" in p
    assert "validation = twins of 04, 08, 09, 10 and the towns of seeds 7, 11, 23" in p
    s = seen_on_page(["town1", "town2", "town1@kitti"])
    assert s.startswith("town1: training (CNN-D, Baseline 2 (ED), Baseline 1 (ED, no semantics))")
    assert "town2: first selection (CNN-D)" in s and "not held-out results" in s
    assert seen_on_page(["town1-seed31", "town2-seed42@kitti"]).startswith("none")


def _benchmark_rows():
    import pandas as pd

    rows = []
    for prof in ("clean", "kitti"):
        for town in ("town1", "town2"):
            for model in ("cnn-d", "ed", "ed-nosem"):
                for k, turns in enumerate((1, 1, 2, 3)):
                    ok = not (prof == "kitti" and model == "ed-nosem" and k == 0)
                    rows.append({"town": town, "model": model, "route": f"{town}-{k}", "turns": turns,
                                 "instruction": "go", "gt_tokens": "L", "nle_tokens": "L", "nle_exact": True,
                                 "success": ok, "failure": "" if ok else "wrong turn", "steps": 3,
                                 "distance_m": 1.0, "waypoints": "1/1", "profile": prof})
    return pd.DataFrame(rows)


def test_tables4_5_page_has_a_kitti_block_beside_clean_and_marks_the_paper_column_carla():
    from kitti_lang.eval.report import benchmark_markdown

    df = _benchmark_rows()
    src = {f"{t}{'' if p == 'clean' else '@kitti'}": {"kind": "town", "root": "/x"} for p in ("clean", "kitti")
           for t in ("town1", "town2")}
    text = benchmark_markdown(df, "kitti-lang benchmark --profiles clean,kitti", {}, src, 60.0, 2)
    head = text[:text.index("## town1")]
    assert "train = town1 and the towns of seeds 13, 25, 34 (training towns)" in head
    assert "test = twins of 00, 01, 02, 03, town2 and the towns of seeds 31, 42" in head
    assert "town1: training" in head and "CARLA" in head and "rows of each of **clean**, **kitti**" in head
    assert "## town1 (train town)" in text and "## town2 (test town)" in text
    t1 = text[text.index("## town1"):text.index("## town2")]
    assert "| model | 1 turn | 2 turns | 3 turns | all | paper, CARLA (1/2/3) |" in t1
    rows = [r.split(" | ")[0].lstrip("| ") for r in t1.splitlines() if r.startswith("| ") and " — " in r]
    assert rows == [f"{m} ({n}) — {p}" for p in ("clean", "kitti")
                    for m, n in (("cnn-d", "Ours (CNN-D)"), ("ed", "Baseline 2"), ("ed-nosem", "Baseline 1"))]
    assert "| ed-nosem (Baseline 1) — kitti | 1/2 | 1/1 | 1/1 | 3/4 | 30/7/0 |" in t1
    assert "Failure reasons (kitti): ed-nosem: wrong turn ×1" in t1


def test_summary_names_the_commit_of_each_page_it_summarises(tmp_path):
    from kitti_lang.eval.report import write_summary

    _benchmark_rows().to_csv(tmp_path / "tables4-5.csv", index=False)
    (tmp_path / "tables4-5.md").write_text("# T\n\n> - **Commit:** `1234abc`.\n")
    (tmp_path / "wgn.md").write_text("# W\n\nno commit here\n")
    text = write_summary(tmp_path).read_text()
    assert "From tables4-5.csv; page written at commit `1234abc`." in text
    assert "## Waypoint networks — [wgn.md](wgn.md)\n\nPage commit not recorded on the page." in text
    assert "| town1 (train) | cnn-d — clean |" in text and "| paper, CARLA |" in text
    assert text.index("town1 (train) | ed-nosem — clean") < text.index("town1 (train) | cnn-d — kitti")


def test_wgn_report_reads_each_worlds_profile_from_its_data_record():
    """'04' is the clean twin in a results file made with KITTI_LANG_PROFILE=clean and the KITTI-like one under the
    twins' default profile: the data record's name (built as) decides, not today's default."""
    from kitti_lang.eval.wgn_report import _groups

    res = {"worlds": ["04", "04@kitti", "town1-seed7"],
           "data": [{"world": "04"}, {"world": "04@kitti"}, {"world": "town1-seed7"}]}
    assert _groups(res) == [("town1-seed7", [("clean", ["town1-seed7"])]),
                            ("twins 04", [("clean", ["04"]), ("kitti", ["04@kitti"])])]
    assert _groups({"worlds": ["04"], "data": [{"world": "04@kitti"}]}) == [("twins 04", [("kitti", ["04"])])]
    assert _groups({"worlds": ["04@clean"], "data": [{"world": "04"}]}) == [("twins 04", [("clean", ["04@clean"])])]


def _make_var(name: str) -> str:
    import subprocess

    out = subprocess.run(["make", "-s", "--no-print-directory", "-f", "Makefile", "-f", "-", f"print-{name}"],
                         input="print-%:\n\t@echo '$($*)'\n", capture_output=True, text=True, cwd=repo_root(),
                         timeout=30, check=True)
    return out.stdout.strip()


def test_make_reports_worlds_follow_the_protocol_and_each_page_group_has_a_target():
    import shutil

    import pytest

    from kitti_lang.config import split_world, validation_worlds, world_role
    from kitti_lang.waypoint.select import check_selection_worlds

    if shutil.which("make") is None:
        pytest.skip("make is not installed")

    def canon(w):  # NAME@clean is NAME built clean
        base, prof = split_world(w)
        return base, prof or ("kitti" if base.isdigit() else "clean")

    val = _make_var("VAL_WORLDS").split(",")
    check_selection_worlds(val)  # no test world
    assert sorted(map(canon, val)) == sorted((w, p) for w in validation_worlds() for p in ("clean", "kitti"))
    test = _make_var("TEST_WORLDS").split(",")
    assert {world_role(w) for w in test} == {"test"} and len(set(map(canon, test))) == len(test) == 10
    text = (repo_root() / "Makefile").read_text()
    recipe = text.split("\nreports: reports-guard\n", 1)[1].split("\n\n", 1)[0]
    targets = list(dict.fromkeys(w.strip(";:&\\") for w in recipe.split() if w.startswith("reports-")))
    assert targets == ["reports-selection", "reports-replay", "reports-tables", "reports-unseen", "reports-wgn",
                       "reports-axes", "reports-nle", "reports-realism", "reports-bench", "reports-summary"], recipe
    groups = {"selection": ["selection.md"], "replay": ["replay.md", "replay.json"],
              "tables": ["table6.md", "table6.csv", "table6.png", "tables4-5.md", "tables4-5.csv"],
              "unseen": ["unseen/"], "wgn": ["wgn.md"], "axes": ["axes/"], "nle": ["nle.md"],
              "realism": ["realism.md", "realism.csv", "realism.png"],
              "bench": ["bench-synth.md", "bench-ray.md", "bench-full-eval.md", "bench-full-eval.json"],
              "summary": ["summary.md"]}
    for t in groups:
        assert f"\nreports-{t}: reports-guard\n\t$(call timed,reports-{t}," in text, t
    # every page under reports/ belongs to one of the groups that make reports runs
    made = {p for ps in groups.values() for p in ps}
    on_disk = {p.name + "/" if p.is_dir() else p.name for p in (repo_root() / "reports").iterdir()}
    assert on_disk <= made, sorted(on_disk - made)


def test_a_page_of_several_profiles_is_written_after_each_profile_and_summary_has_a_command(tmp_path):
    import pandas as pd
    from typer.testing import CliRunner

    from kitti_lang.cli import _register, app
    from kitti_lang.cli.evaluate import _per_profile

    seen = []
    df, src = _per_profile(["clean", "kitti"], lambda: (pd.DataFrame([{"town": "town1", "x": 1}]), {"town1": {}}),
                           done=lambda d, s: seen.append((list(d["profile"]), sorted(s))))
    assert seen == [(["clean"], ["town1"])]  # after the first profile, not after the last
    assert list(df["profile"]) == ["clean", "kitti"] and sorted(src) == ["town1", "town1@kitti"]
    _register()
    _benchmark_rows().to_csv(tmp_path / "tables4-5.csv", index=False)
    r = CliRunner().invoke(app, ["summary", "--out", str(tmp_path)])
    assert r.exit_code == 0 and (tmp_path / "summary.md").is_file(), r.output
    r = CliRunner().invoke(app, ["summary", "--out", str(tmp_path / "none")])
    assert r.exit_code == 1 and "no such folder of report pages" in r.output


def test_selection_page_names_the_profile_of_each_world(tmp_path):
    from kitti_lang.eval.select_report import write_selection_report

    res = {"worlds": ["04@clean", "04@kitti"], "model": "cnn-d", "town_counts": {"1": 6, "2": 3, "3": 2},
           "criterion": "most successes", "variants": {"current": "today"}, "table": {"current": {"04@clean": [3, 3],
           "04@kitti": [2, 3]}}, "totals": {"current": 5}, "chosen": "current", "git_commit": "abc1234",
           "rows": [{"variant": "current", "world": "04@kitti", "route": "04-r02", "success": False, "failure": "wrong turn"}]}
    text = write_selection_report(res, tmp_path / "s.md").read_text()
    assert "rows of each of **clean**, **kitti**" in text
    assert "| current **(chosen)** | today | 3/3 | 2/3 | 5/6 |" in text and "| current | 04@kitti | 04-r02 | wrong turn |" in text


def test_the_nle_page_names_its_evaluation_commit_in_its_header():
    import re

    from kitti_lang.eval.report import page_commit_words

    page = repo_root() / "reports" / "nle.md"
    text = page.read_text()
    evaluated = re.search(r"`kitti-lang nle-eval` at commit `([0-9a-f]{7,40}[^`]*)`", text).group(1)
    assert "> **What this page measures.**" in text.split("## How these numbers were made")[0]
    assert page_commit_words(page) == f"written at commit `{evaluated}`"  # not the checkpoint's training commit
