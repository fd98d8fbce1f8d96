"""Checkpoints: one folder per network, ``model.pt`` (state dict), ``config.json`` (the full
:class:`WgnSettings` plus the BEV spec) and ``record.json`` (the data it was trained on: worlds, sample
counts, dataset keys, seeds, git commit, timings, training history, the command).

The three default checkpoints ship in ``kitti_lang/resources/models/wgn/<model>/``. To run every command (replay,
sweep, benchmark, wgn eval) with other checkpoints, point ``$KITTI_LANG_WGN_DIR`` at a folder holding
``<model>/`` checkpoint folders: the models found there replace the shipped ones, the others stay shipped, and
every report names the folders it used (:func:`overrides`)."""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from importlib import resources
from pathlib import Path

from kitti_lang.errors import ModelError
from kitti_lang.waypoint.settings import MODEL_NAMES, WgnSettings

FILES = ("model.pt", "config.json", "record.json")
WGN_DIR_ENV = "KITTI_LANG_WGN_DIR"


def shipped_dir(model: str) -> Path:
    if model not in MODEL_NAMES:
        raise ModelError(f"unknown waypoint model {model!r}; expected one of {', '.join(MODEL_NAMES)}")
    return Path(str(resources.files("kitti_lang") / "resources" / "models" / "wgn" / model))


def overrides() -> dict[str, str]:
    """Model name -> checkpoint folder for the models that ``$KITTI_LANG_WGN_DIR`` replaces (empty: all shipped)."""
    env = os.environ.get(WGN_DIR_ENV)
    if not env:
        return {}
    base = Path(env).expanduser()
    if not base.is_dir():
        raise ModelError(f"${WGN_DIR_ENV}={env}: no such folder (it should hold <model>/ checkpoint folders)")
    found = {m: str((base / m).resolve()) for m in MODEL_NAMES if (base / m / "model.pt").is_file()}
    if not found:
        raise ModelError(f"${WGN_DIR_ENV}={env}: holds none of {', '.join(f'{m}/model.pt' for m in MODEL_NAMES)}")
    return found


def default_dir(model: str) -> Path:
    """The checkpoint folder of ``model``: ``$KITTI_LANG_WGN_DIR/<model>`` when there, else the shipped one."""
    shipped = shipped_dir(model)
    over = overrides().get(model)
    return Path(over) if over else shipped


def save(path: str | Path, model, settings: WgnSettings, spec, record: dict) -> Path:
    """Write a checkpoint folder atomically (temp folder, then rename over any old one)."""
    import torch

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{path.name}-", dir=path.parent))
    try:
        state = {k: v.detach().cpu() for k, v in model.state_dict().items()}
        torch.save(state, tmp / "model.pt")
        cfg = {"settings": settings.model_dump(mode="json"), "bev_spec": spec.as_dict()}
        (tmp / "config.json").write_text(json.dumps(cfg, indent=2) + "\n")
        (tmp / "record.json").write_text(json.dumps(record, indent=2, default=str) + "\n")
        if path.exists():
            old = path.with_name(f".{path.name}-old-{os.getpid()}")
            path.rename(old)
            tmp.rename(path)
            shutil.rmtree(old, ignore_errors=True)
        else:
            tmp.rename(path)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return path


def load(path: str | Path):
    """(state_dict, WgnSettings, BevSpec, record) of a checkpoint folder; ModelError naming what is wrong."""
    import torch
    from pydantic import ValidationError

    from kitti_lang.bev import BevSpec, HeightRule

    path = Path(path)
    missing = [f for f in FILES if not (path / f).is_file()]
    if missing:
        raise ModelError(f"{path}: not a waypoint checkpoint (missing {', '.join(missing)}); "
                         "make one with: kitti-lang train wgn --model cnn-d")
    try:
        cfg = json.loads((path / "config.json").read_text())
        record = json.loads((path / "record.json").read_text())
        settings = WgnSettings.model_validate(cfg["settings"])
        sd = dict(cfg["bev_spec"])
        sd["height"] = HeightRule(**{k: tuple(v) if isinstance(v, list) else v for k, v in sd["height"].items()})
        spec = BevSpec(**sd)
    except (OSError, json.JSONDecodeError, KeyError, TypeError, ValidationError) as e:
        raise ModelError(f"{path}/config.json: does not fit this version of kitti-lang ({e.__class__.__name__}: "
                         f"{str(e).splitlines()[0]})") from None
    try:
        state = torch.load(path / "model.pt", map_location="cpu", weights_only=True)
    except Exception as e:  # torch raises many kinds here
        raise ModelError(f"{path}/model.pt: cannot read the weights ({e.__class__.__name__}: {e})") from None
    return state, settings, spec, record
