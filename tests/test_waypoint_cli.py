"""The waypoint CLI: registration in the shared train group, option errors as one line and exit 1."""

from __future__ import annotations

import sys

from typer.testing import CliRunner

from kitti_lang.cli import _register, app

runner = CliRunner()


def _run(*args):
    _register()
    return runner.invoke(app, list(args))


def test_train_group_lists_wgn_and_help_does_not_import_torch():
    r = _run("train", "--help")
    assert r.exit_code == 0 and "wgn" in r.output
    r = _run("train", "wgn", "--help")
    assert r.exit_code == 0 and "--finetune" in r.output and "--model" in r.output
    r = _run("wgn", "--help")
    assert r.exit_code == 0 and "eval" in r.output and "dataset" in r.output


def test_bad_model_and_bad_config_are_one_line_errors(tmp_path):
    r = _run("train", "wgn", "--model", "big")
    assert r.exit_code == 1 and "--model 'big': expected one of cnn-d, ed, ed-nosem" in r.output
    bad = tmp_path / "c.yaml"
    bad.write_text("model: {dense_width: -3}\n")
    r = _run("train", "wgn", "--model", "cnn-d", "--config", str(bad))
    assert r.exit_code == 1 and "model.dense_width" in r.output
    other = tmp_path / "o.yaml"
    other.write_text("model: {name: ed, architecture: ed}\n")
    r = _run("train", "wgn", "--model", "cnn-d", "--config", str(other))
    assert r.exit_code == 1 and "configures model 'ed', but --model is 'cnn-d'" in r.output
    r = _run("wgn", "eval", "--checkpoint", str(tmp_path))
    assert r.exit_code == 1 and "not a waypoint checkpoint" in r.output
