"""$KITTI_LANG_WGN_DIR: other checkpoints replace the shipped ones for every command, and reports say so."""

from __future__ import annotations

import shutil

import pytest

from kitti_lang.errors import ModelError
from kitti_lang.waypoint import checkpoint
from kitti_lang.waypoint.checkpoint import WGN_DIR_ENV


def test_without_the_variable_every_model_is_shipped(monkeypatch):
    monkeypatch.delenv(WGN_DIR_ENV, raising=False)
    assert checkpoint.overrides() == {}
    assert checkpoint.default_dir("cnn-d") == checkpoint.shipped_dir("cnn-d")


def test_a_folder_replaces_only_the_models_it_holds(tmp_path, monkeypatch):
    shutil.copytree(checkpoint.shipped_dir("ed"), tmp_path / "ed")
    monkeypatch.setenv(WGN_DIR_ENV, str(tmp_path))
    assert checkpoint.default_dir("ed") == (tmp_path / "ed").resolve()
    assert checkpoint.default_dir("cnn-d") == checkpoint.shipped_dir("cnn-d")
    assert set(checkpoint.overrides()) == {"ed"}
    from kitti_lang.eval.report import how_made

    text = how_made("kitti-lang sweep", {}, {})
    assert f"from ${WGN_DIR_ENV}: ed {(tmp_path / 'ed').resolve()}" in text
    from kitti_lang.waypoint import WaypointPredictor

    assert WaypointPredictor.load("ed").path == (tmp_path / "ed").resolve()


def test_a_folder_without_checkpoints_is_an_error_that_names_it(tmp_path, monkeypatch):
    monkeypatch.setenv(WGN_DIR_ENV, str(tmp_path))
    with pytest.raises(ModelError, match="holds none of"):
        checkpoint.default_dir("cnn-d")
    monkeypatch.setenv(WGN_DIR_ENV, str(tmp_path / "missing"))
    with pytest.raises(ModelError, match="no such folder"):
        checkpoint.default_dir("cnn-d")
