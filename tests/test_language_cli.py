"""`kitti-lang encode` and `kitti-lang train nle` through the typer app."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from typer.testing import CliRunner

from kitti_lang import cli

cli._register()
runner = CliRunner()


def _run(*args, input=None):
    return runner.invoke(cli.app, list(args), input=input)


def test_encode_prints_one_line_per_instruction():
    r = _run("encode", "Take the first left at the crossroad followed by the third right",
             "take second right and then third left")
    assert r.exit_code == 0, r.output
    assert r.stdout.splitlines() == ["L NR NR R", "NR R NL NL L"]


def test_encode_json_and_file(tmp_path):
    f = tmp_path / "instr.txt"
    f.write_text("skip the first right and take the next one, take a right at the traffic signal\n\nturn left\n")
    r = _run("encode", "--file", str(f), "--json")
    assert r.exit_code == 0, r.output
    lines = [json.loads(x) for x in r.stdout.splitlines()]
    assert all(0.9 <= line.pop("model_confidence") <= 1.0 for line in lines)
    assert lines == [
        {"instruction": "skip the first right and take the next one, take a right at the traffic signal",
         "encoding": ["NR", "R", "TR"], "rules_encoding": ["NR", "R", "TR"], "disagrees_with_rules": False,
         "encoding_from": "model"},
        {"instruction": "turn left", "encoding": ["L"], "rules_encoding": ["L"], "disagrees_with_rules": False,
         "encoding_from": "model"},
    ]


def test_encode_falls_back_on_the_rules_where_the_model_is_unsure():
    text = "Go left at the crossroads, right at the next one and left again at the lights"
    r = _run("encode", "--json", text)
    assert r.exit_code == 0, r.output
    line = json.loads(r.stdout)
    assert line["encoding"] == line["rules_encoding"] == ["L", "R", "TL"] and line["encoding_from"] == "rules"
    assert line["disagrees_with_rules"] and line["model_encoding"] != line["encoding"]
    assert line["model_confidence"] < 0.9
    bare = _run("encode", "--json", "--model-alone", text)
    assert bare.exit_code == 0 and json.loads(bare.stdout)["encoding"] == line["model_encoding"]
    bad = _run("encode", "--fallback-below", "1.5", text)
    assert bad.exit_code != 0 and "Traceback" not in bad.output


def test_encode_help_names_the_fallback_default():
    from kitti_lang.cli.language import FALLBACK_DEFAULT
    from kitti_lang.language.encode import RULES_FALLBACK_BELOW

    assert FALLBACK_DEFAULT == RULES_FALLBACK_BELOW
    r = _run("encode", "--help")
    assert r.exit_code == 0 and "--fallback-below" in r.output


def test_encode_error_lines_and_exit_code():
    r = _run("encode", "turn left", "asdfgh qwerty", "")
    assert r.exit_code == 1
    out = r.stdout.splitlines()
    assert out[0] == "L"
    assert out[1].startswith("error: no driving behaviour found in 'asdfgh qwerty'")
    assert out[2].startswith("error:")
    assert "Traceback" not in r.output
    rj = _run("encode", "--json", "turn left", "hello")
    assert rj.exit_code == 1
    second = json.loads(rj.stdout.splitlines()[1])
    assert second["instruction"] == "hello" and "error" in second and "encoding" not in second


def test_encode_rules_engine_and_bad_inputs(tmp_path):
    r = _run("encode", "--engine", "rules", "take the third left")
    assert r.exit_code == 0 and r.stdout.strip() == "NL NL L"
    r = _run("encode", "--file", str(tmp_path / "missing.txt"))
    assert r.exit_code == 1 and "missing.txt: cannot read" in r.output and "Traceback" not in r.output
    r = _run("encode")
    assert r.exit_code == 1 and "no instruction given" in r.output


def test_train_group_has_nle():
    r = _run("train", "--help")
    assert r.exit_code == 0 and "nle" in r.stdout
    r = _run("train", "nle", "--help")
    assert r.exit_code == 0 and "--seed" in r.stdout


def test_module_entry_point_encodes():
    p = subprocess.run([sys.executable, "-m", "kitti_lang", "encode", "take the second left at the traffic lights"],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() == "TNL TL"


@pytest.mark.slow
def test_train_nle_smoke(tmp_path):
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text("corpus: {n_train: 64, n_val: 16, n_test: 16, n_heldout: 16, n_null_train: 8, n_null_eval: 8}\n"
                   "model: {embedding_dim: 16, hidden_size: 16, window: 3}\nbatch_size: 16\nthreads: 1\n")
    r = _run("train", "nle", "--config", str(cfg), "--out", str(tmp_path / "m"), "--epochs", "1",
             "--max-steps", "2", "--no-eval", "--seed", "5")
    assert r.exit_code == 0, r.output
    meta = json.loads((tmp_path / "m" / "config.json").read_text())
    assert meta["config"]["seed"] == 5 and meta["config"]["corpus"]["seed"] == 5


def test_encode_refuses_instructions_longer_than_an_encoding():
    """Per instruction: more decisions than an encoding holds, more words than the NLE reads (200; 251 words fit
    in the 2,000 characters the command accepts at all, see test_hostile); each gets its JSON error line."""
    twenty = ", ".join(["turn left", "turn right"] * 10)
    many_words = "x " * 250 + "turn left"
    assert len(many_words) <= 2000
    for engine in ("rules", "model"):
        r = _run("encode", "--engine", engine, "--json", twenty, many_words)
        assert r.exit_code == 1, r.output
        a, b = [json.loads(x) for x in r.stdout.splitlines()]
        assert "encoding" not in a and "20 junction decisions" in a["error"], a
        assert "encoding" not in b and "at most 200" in b["error"], b["error"]
        assert "Traceback" not in r.output
    r = _run("encode", "--json", "turn left", "x " * 50_000 + "turn left")  # beyond 2,000 characters: refused whole
    assert r.exit_code == 1 and not r.stdout and "at most 2,000" in r.output, r.output
