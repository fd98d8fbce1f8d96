"""What the CLI runs: train (and fine-tune) a network into a checkpoint, evaluate checkpoints on held-out
worlds at yaw perturbations, write ``reports/wgn.md``.

    train(settings, out)        -> _base_data(); _train or init; _finetune(); checkpoint.save()
    evaluate(predictor, worlds) -> eval sets (cached, shared by every model) -> predict -> judge -> tables
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

from kitti_lang.errors import ConfigError
from kitti_lang.provenance import git_commit, portable_command, portable_path
from kitti_lang.waypoint import checkpoint
from kitti_lang.waypoint.dataset import WgnData, cached_world_data, open_world
from kitti_lang.waypoint.settings import LabelSettings, SamplingSettings, WgnSettings

EVAL_YAWS = (0, 10, 20, 30, 40, 50, 60)
EVAL_SEED = 1000
FINETUNE_SEED = 500


def _world_data(names, n: int, sampling: SamplingSettings, labels: LabelSettings, spec, seed: int, progress, log,
                yaws=None, lateral=True, worlds_out: dict | None = None) -> tuple[WgnData, list[dict]]:
    parts, record = [], []
    for k, name in enumerate(names):
        w = open_world(name, progress=progress)
        if worlds_out is not None:
            worlds_out[w.name] = w
        t0 = time.time()
        d, key = cached_world_data(w, n, sampling, labels, spec, seed + k, yaws, lateral, progress)
        record.append({"world": w.name, "source": w.source.get("kind"), "samples": len(d), "base_poses": n,
                       "seed": seed + k, "dataset_key": key, "cache": portable_path(d.meta.get("cache")),
                       "build_s": d.meta.get("seconds"), "load_s": round(time.time() - t0, 1)})
        if log:
            log(f"data {w.describe()}: {len(d)} samples ({key}) {d.summary()['labels_by_option']}")
        parts.append(d)
    return (WgnData.concat(parts) if len(parts) > 1 else parts[0]), record


def check_training_worlds(names, what: str = "--worlds", sequences=None) -> None:
    """Refuse to train on a held-out world: a KITTI sequence or town whose protocol role
    (:func:`kitti_lang.config.world_role`) is ``test`` (the twins of 00-03, town2, test seeds, any
    ``<town>-seed2``) or ``validation`` (the twins of 04, 08-10, validation seeds). Train towns, other seeds
    and the fine-tuning twins are allowed, under any realism profile (``town1@kitti-random``, ``05@kitti``:
    :func:`kitti_lang.waypoint.dataset.parse_world`); an unknown profile is refused too."""
    from kitti_lang.config import refuse_test_worlds
    from kitti_lang.waypoint.dataset import parse_world

    for n in names:
        parse_world(n)
    refuse_test_worlds(names, what, "training", sequences, also_validation=True)


def train(settings: WgnSettings, out: str | Path, *, init: str | Path | None = None, spec=None, progress=None,
          log=None, command: str = "") -> Path:
    """Train ``settings.model`` on ``settings.data.worlds`` (or start from the checkpoint ``init``), then
    fine-tune on ``settings.finetune.worlds`` if set; write the checkpoint folder ``out``. Held-out worlds
    are refused (:func:`check_training_worlds`)."""
    import torch

    from kitti_lang.bev import BevSpec
    from kitti_lang.waypoint.nets import build
    from kitti_lang.waypoint.train import train_net

    spec = spec or BevSpec()
    t0 = time.time()
    d = settings.data
    check_training_worlds(d.worlds, "--worlds")
    if settings.finetune is not None:
        check_training_worlds(settings.finetune.worlds, "--finetune")
    base, base_rec = _world_data(d.worlds, d.sampling.poses, d.sampling, d.labels, spec, d.seed, progress, log)
    record: dict = {"model": settings.model.name, "command": portable_command(command), "git_commit": git_commit(short=False),
                    "torch": torch.__version__, "threads": settings.train.threads, "data": base_rec,
                    "bev_spec": spec.as_dict()}
    if init is not None:
        state, s0, _, rec0 = checkpoint.load(init)
        if s0.model != settings.model:
            raise ConfigError(f"--init {init}: holds a {s0.model.name} network with other settings than --model "
                              f"{settings.model.name}")
        net = build(settings.model, spec.shape)
        net.load_state_dict(state)
        record["init"] = {"path": portable_path(init), "record": rec0}
        if log:
            log(f"base weights from {init}")
    else:
        res = train_net(settings, base, spec, progress=progress, log=log)
        net = res.net
        record["train"] = {"seconds": round(res.seconds, 1), "train_samples": res.n_train, "val_samples": res.n_val,
                           "history": res.history}
    if settings.finetune is not None and settings.finetune.worlds:
        ft = settings.finetune
        # skew oversampling (SamplingSettings.skew_share) is for the base towns only; the twins keep plain sampling
        fsampling = d.sampling.model_copy(update={"skew_share": 0.0})
        fdata, frec = _world_data(ft.worlds, ft.poses, fsampling, d.labels, spec, FINETUNE_SEED, progress, log)
        res = train_net(settings, fdata, spec, net=net, epochs=ft.epochs, lr=ft.lr, mix=base,
                        mix_share=ft.mix_base_share, progress=progress, log=log)
        net = res.net
        record["finetune"] = {"data": frec, "seconds": round(res.seconds, 1), "history": res.history}
    record["total_seconds"] = round(time.time() - t0, 1)
    return checkpoint.save(out, net, settings, spec, record)


def eval_data(worlds, n: int, labels: LabelSettings, spec, yaws=EVAL_YAWS, progress=None, log=None,
              worlds_out: dict | None = None) -> tuple[WgnData, list[dict]]:
    """The evaluation set: ``n`` base poses per world, each at every |yaw| in ``yaws`` (cached)."""
    return _world_data(worlds, n, SamplingSettings(), labels, spec, EVAL_SEED, progress, log, yaws=tuple(yaws),
                       lateral=False, worlds_out=worlds_out)


def evaluate_world(predictors: dict, world: str, n: int, yaws=EVAL_YAWS, progress=None, log=None) -> dict:
    """One world of :func:`evaluate`: its evaluation set (cached) judged for every predictor. Computed from its
    arguments alone, so worlds can be evaluated in any order or process (``wgn eval --jobs``) and
    :func:`assemble_results` gives the same results as one pass over all worlds."""
    from kitti_lang.waypoint import evaluate as ev

    first = next(iter(predictors.values()))
    labels = first.settings.data.labels
    opened: dict = {}
    data, rec = eval_data([world], n, labels, first.spec, yaws, progress, log, worlds_out=opened)
    graphs = {w.name: w.graph for w in opened.values()}
    roads = ev.sample_roads(data, graphs, labels)
    rows = {}
    for name, p in predictors.items():
        t0 = time.time()
        out = p.predict_grid(data.bev if p.input_kind == "semantic" else data.occ)
        r = ev.judge_dataset(data, out["waypoint"], graphs, p.spec, labels, roads)
        rows[name] = {"summary": ev.summary(r),
                      "by_yaw_decision": ev.table(r, "yaw_deg", r.approach),
                      "by_yaw_in_junction": ev.table(r, "yaw_deg", r.in_junction),
                      "by_yaw_all": ev.table(r, "yaw_deg"),
                      "by_token_decision_0": ev.table(r, "token", r.approach & (r.yaw_deg == 0)),
                      "by_token_decision_60": ev.table(r, "token", r.approach & (r.yaw_deg == max(yaws))),
                      "by_token_all": ev.table(r, "token"),
                      "scene": ev.scene_accuracy(data, out["scene"]),
                      "seconds": round(time.time() - t0, 1)}
        if log:
            s = rows[name]["summary"]
            log(f"{name} on {world}: decision {s['decision']:.1f}% ({s['n_decision']}), in junction "
                f"{s['in_junction']:.1f}% ({s['n_in_junction']}), all {s['all']:.1f}% ({s['n_all']}), "
                f"median dist {s['dist_m']:.2f} m")
    return {"world": world, "data": rec, "rows": rows}


def assemble_results(predictors: dict, worlds, n: int, yaws, parts: list[dict]) -> dict:
    """The results of :func:`evaluate` from the :func:`evaluate_world` parts of ``worlds`` (any order): worlds,
    data records and each model's rows in the order of ``worlds``."""
    by_world = {p["world"]: p for p in parts}
    if sorted(by_world) != sorted(worlds) or len(parts) != len(worlds):
        raise ConfigError(f"evaluation parts of {sorted(by_world)} do not match the worlds {list(worlds)}")
    first = next(iter(predictors.values()))
    results = {"worlds": list(worlds), "base_poses_per_world": n, "yaws_deg": list(yaws), "seed": EVAL_SEED,
               "git_commit": git_commit(),
               "labels": first.settings.data.labels.model_dump(mode="json"), "models": {}}
    results["data"] = [r for w in worlds for r in by_world[w]["data"]]
    for name, p in predictors.items():
        results["models"][name] = {"checkpoint": portable_path(p.path), "record": _brief_record(p.record),
                                   "worlds": {w: by_world[w]["rows"][name] for w in worlds}}
    return results


def evaluate(predictors: dict, worlds, n: int, yaws=EVAL_YAWS, progress=None, log=None) -> dict:
    """Evaluate each predictor (name -> WaypointPredictor) on the same evaluation sets; JSON-ready results.
    In this process, world by world; ``kitti_lang.eval.wgn_eval`` runs the worlds as parallel jobs."""
    parts = [evaluate_world(predictors, w, n, yaws, progress, log) for w in worlds]
    return assemble_results(predictors, worlds, n, yaws, parts)


def load_predictors(models=(), checkpoints=(), no_snap: bool = False) -> dict:
    """The networks to evaluate by name: the checkpoint folders ``checkpoints`` (named ``<model>@<folder>``),
    else the shipped ``models``; with ``no_snap`` also each snapping CNN-D without its road snapping (the
    network's own mean, named ``<name> (no snap)``)."""
    import copy

    from kitti_lang.waypoint.predictor import WaypointPredictor
    from kitti_lang.waypoint.snap import SnapSettings

    if checkpoints:
        preds = {}
        for c in checkpoints:
            wp = WaypointPredictor.load(path=c)
            preds[f"{wp.name}@{c}"] = wp
    else:
        preds = {m: WaypointPredictor.load(m) for m in models}
    if no_snap:
        for name, p in list(preds.items()):
            if p.snap.enabled:
                raw = copy.copy(p)  # the same network, its own mean
                raw.snap = SnapSettings(enabled=False)
                preds[f"{name} (no snap)"] = raw
    return preds


def _brief_record(r: dict) -> dict:
    out = {k: r.get(k) for k in ("model", "command", "git_commit", "total_seconds", "reproduce")}
    out["data"] = r.get("data")
    base = r.get("init", {}).get("record", r)
    if "train" in base:
        out["train_seconds"] = base["train"].get("seconds")
        out["base_command"] = base.get("command")
    if "finetune" in r:
        out["finetune"] = {"worlds": [d["world"] for d in r["finetune"]["data"]], "seconds": r["finetune"]["seconds"]}
    return out


def save_results(results: dict, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(results, indent=1, default=lambda o: o.item() if isinstance(o, np.generic) else str(o)) + "\n")
    return path
