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
