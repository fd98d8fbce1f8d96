"""``kitti-lang wgn eval --jobs N``: the worlds as parallel jobs, merged into the results of one pass (the merge
that tools/select_merge.py did by hand)."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from kitti_lang.cli import _register, app
from kitti_lang.errors import ConfigError
from kitti_lang.eval import wgn_eval
from kitti_lang.waypoint import pipeline

runner = CliRunner()


class _Pred:
    """What assemble_results reads of a predictor."""

    def __init__(self, name):
        from kitti_lang.waypoint.settings import preset

        self.settings = preset("cnn-d")
        self.path = f"outputs/wgn/{name}"
        self.record = {"model": "cnn-d", "command": f"kitti-lang train wgn --out outputs/wgn/{name}"}


def _fake_world(predictors, world, n, yaws, progress=None, log=None):
    """A world's part computed from its arguments alone (as evaluate_world's is)."""
    if log:
        log(f"evaluated {world}")
    h = sum(map(ord, world))
    return {"world": world, "data": [{"world": world, "samples": n * len(yaws), "seed": 1000}],
            "rows": {name: {"summary": {"decision": float(h % 97 + k), "n": n}} for k, name in enumerate(predictors)}}


def test_parts_in_any_order_give_the_results_of_one_pass(monkeypatch):
    preds = {"cnn-d@a": _Pred("a"), "cnn-d@b": _Pred("b")}
    worlds = ["04", "town1-seed7", "08@kitti"]
    monkeypatch.setattr(pipeline, "evaluate_world", _fake_world)
    monkeypatch.setattr(pipeline, "git_commit", lambda short=True: "abc1234")
    one_log: list[str] = []
    one = wgn_eval.evaluate_worlds(("", (), False), worlds, 5, (0, 60), jobs=1, predictors=preds, log=one_log.append)

    def shuffled_jobs(fn, jobs, n_jobs=1, progress=None, what="", executor="local", address=None):
        # parts finish in reverse order; run_jobs hands them back in job order
        done = {i: fn(j) for i, j in reversed(list(enumerate(jobs)))}
        return [done[i] for i in range(len(jobs))]

    opened: list[str] = []
    monkeypatch.setattr("kitti_lang.waypoint.dataset.open_world", lambda w, progress=None: opened.append(w))

    def shuffled_jobs_after_builds(*a, **k):
        assert opened == worlds  # every world built in this process before any job starts
        return shuffled_jobs(*a, **k)

    monkeypatch.setattr("kitti_lang.eval.parallel.run_jobs", shuffled_jobs_after_builds)
    monkeypatch.setattr(wgn_eval, "_predictors", lambda spec: preds)
    par_log: list[str] = []
    par = wgn_eval.evaluate_worlds(("", (), False), worlds, 5, (0, 60), jobs=3, predictors=preds, log=par_log.append)
    assert json.dumps(par) == json.dumps(one)
    assert par_log == one_log == [f"evaluated {w}" for w in worlds]
    assert par["worlds"] == worlds and list(par["models"]["cnn-d@b"]["worlds"]) == worlds
    assert [d["world"] for d in par["data"]] == worlds
    # a missing or foreign part is an error, not a silently shorter result
    parts = [_fake_world(preds, w, 5, (0, 60)) for w in worlds]
    with pytest.raises(ConfigError, match="do not match"):
        pipeline.assemble_results(preds, worlds, 5, (0, 60), parts[:2])
    with pytest.raises(ConfigError, match="more than once"):
        wgn_eval.evaluate_worlds(("", (), False), ["04", "04"], 5, (0, 60), predictors=preds)


def test_predictor_spec_is_what_a_worker_needs():
    from pathlib import Path

    assert wgn_eval.predictor_spec(["cnn-d", "ed"], None, True) == (("cnn-d", "ed"), (), True)
    assert wgn_eval.predictor_spec((), [Path("outputs/wgn/a/")], False) == ((), ("outputs/wgn/a",), False)


def test_wgn_eval_jobs_options_are_checked_before_any_work(tmp_path):
    _register()
    r = runner.invoke(app, ["wgn", "eval", "--jobs", "0", "--out", str(tmp_path / "e.json")])
    assert r.exit_code != 0 and "--jobs" in r.output
    r = runner.invoke(app, ["wgn", "eval", "--executor", "slurm", "--out", str(tmp_path / "e.json")])
    assert r.exit_code == 1 and "--executor 'slurm'" in r.output
    r = runner.invoke(app, ["wgn", "eval", "--help"])
    assert "--jobs" in r.output


def test_the_hand_merge_tool_is_gone():
    from kitti_lang.provenance import repo_root

    assert not (repo_root() / "tools" / "select_merge.py").exists()
