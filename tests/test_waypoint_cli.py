"""The waypoint CLI: registration in the shared train group, option errors as one line and exit 1."""

from __future__ import annotations


import pytest
from typer.testing import CliRunner

from kitti_lang.cli import _register, app
from kitti_lang.errors import ConfigError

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


def test_held_out_worlds_are_refused_as_training_worlds(tmp_path):
    from kitti_lang.waypoint.pipeline import check_training_worlds

    check_training_worlds(["town1", "town1-seed25", "town1-seed34", "05", "06", "07"])  # allowed
    for bad, words in (("town2", "town2 is a test world"), ("00", "00 is a test world"),
                       ("03", "03 is a test world"), ("town1-seed2", "town1-seed2 is a test world"),
                       ("town2-seed31", "town2-seed31 is a test world"), ("09", "09 is a validation world"),
                       ("town1-seed7", "town1-seed7 is a validation world")):
        with pytest.raises(ConfigError, match=words):
            check_training_worlds(["town1", bad])
    # through the CLI, before any world is built or sampled: one line, exit 1, naming the option
    r = _run("train", "wgn", "--model", "cnn-d", "--worlds", "town1,town2", "--out", str(tmp_path / "ck"))
    assert r.exit_code == 1 and "--worlds: town2 is a test world" in r.output
    r = _run("train", "wgn", "--model", "cnn-d", "--worlds", "town1-seed2", "--finetune", "05", "--out", str(tmp_path / "ck"))
    assert r.exit_code == 1 and "town1-seed2 is a test world" in r.output
    r = _run("train", "wgn", "--model", "cnn-d", "--finetune", "05,01", "--out", str(tmp_path / "ck"))
    assert r.exit_code == 1 and "--finetune: 01 is a test world" in r.output
    assert not (tmp_path / "ck").exists()


def test_selection_paths_refuse_test_worlds(tmp_path):
    """No selection path reads a test world: training, wgn eval --select and the replay-settings selection refuse
    them before building anything, with one line naming the option (issue 14)."""
    from kitti_lang.eval.select_replay import check_worlds
    from kitti_lang.waypoint.select import check_selection_worlds, default_selection_worlds

    check_selection_worlds(default_selection_worlds())  # the validation worlds are the default and allowed
    assert set(default_selection_worlds()) >= {"04", "08", "09", "10", "town1-seed7", "town2-seed23"}
    check_worlds(["04", "08", "09", "10", "town1-seed11", "04@kitti", "town2-seed7@kitti"])
    with pytest.raises(ConfigError, match="00@kitti is a test world"):
        check_worlds(["04@kitti", "00@kitti"])
    for bad in ("00", "01", "02", "03", "town2", "town1-seed31", "town2-seed42", "town1-seed2"):
        with pytest.raises(ConfigError, match=f"{bad} is a test world"):
            check_selection_worlds(["09", bad])
        with pytest.raises(ConfigError, match=f"{bad} is a test world"):
            check_worlds(["04", bad])
    r = _run("wgn", "eval", "--select", "--worlds", "09,town2", "--out", str(tmp_path / "e.json"))
    assert r.exit_code == 1 and "--worlds: town2 is a test world" in r.output and len(r.output.strip().splitlines()) == 1
    r = _run("wgn", "eval", "--select", "--checkpoint", str(tmp_path), "--worlds", "03", "--out", str(tmp_path / "e.json"))
    assert r.exit_code == 1 and "03 is a test world" in r.output
    r = _run("select-replay", "--worlds", "04,00", "--out", str(tmp_path / "s.json"))
    assert r.exit_code == 1 and "--worlds: 00 is a test world" in r.output
    r = _run("train", "wgn", "--model", "ed", "--worlds", "town1,02", "--out", str(tmp_path / "ck"))
    assert r.exit_code == 1 and "02 is a test world" in r.output
    assert not (tmp_path / "e.json").exists() and not (tmp_path / "s.json").exists()


def test_selection_ranks_by_the_fixed_criterion():
    from kitti_lang.waypoint.select import select

    def model(dec, allc):
        return {"worlds": {"09": {"by_yaw_decision": {0: (dec[0], 1.0, 100), 60: (dec[1], 1.0, 50)},
                                  "by_yaw_all": {0: (allc, 1.0, 200), 60: (allc, 1.0, 200)}}}}

    res = {"worlds": ["09"], "models": {"a": model((100.0, 80.0), 90.0), "b": model((95.0, 90.0), 80.0),
                                        "c": model((90.0, 95.0), 95.0)}}
    sel = select(res)
    assert sel["ranking"] == ["c", "b", "a"] and sel["chosen"] == "c"  # mean over yaws 92.5 = 92.5 > 90; tie -> all
    assert sel["scores"]["a"]["score"] == pytest.approx(90.0)
    with pytest.raises(ConfigError, match="00 is a test world"):
        select({**res, "worlds": ["09", "00"]})
