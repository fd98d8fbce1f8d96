"""Checkpoint selection on validation worlds only: ``kitti-lang wgn eval --select``.

The protocol (sequences.yaml roles, :func:`kitti_lang.config.world_role`): candidates are compared on the
validation worlds (twins of 04, 08, 09, 10 and the towns of the validation seeds), never on a test world (twins
of 00-03, town2, test seeds), so that the test numbers reported afterwards were not used to choose.

Criterion, fixed before any candidate is seen: the decision accuracy (approach cases, branch in view) pooled over
the selection worlds at each yaw perturbation, averaged over the yaws (every angle of Table VI weighs the same);
ties (equal after rounding to 0.05 points) are broken by the pooled accuracy over all cases.

Gate (issue 13: a network trained for KITTI-like worlds ships only if it is at least as good as today's on the
clean worlds): with an ``incumbent`` (the shipped checkpoint), a candidate is eligible only if its score on the
clean selection worlds (names without a realism profile, or ``@clean``) is at least the incumbent's there, at the
same 0.05-point resolution; the chosen one is the best-ranked eligible candidate (the incumbent always is).
"""

from __future__ import annotations

import math

from kitti_lang.config import refuse_test_worlds, validation_worlds

CRITERION = ("mean over |yaw| of the decision accuracy pooled over the selection worlds (approach cases, branch "
             "in view); ties (equal at 0.05-point resolution) broken by the pooled accuracy over all cases")


GATE = ("a candidate other than the incumbent is eligible only if its criterion on the clean selection worlds is "
        "at least the incumbent's there (0.05-point resolution)")


def check_selection_worlds(worlds, what: str = "--worlds", sequences=None) -> None:
    """Refuse a selection that reads a test world (one-line ConfigError), also as ``NAME@PROFILE``, and a world
    whose profile is unknown."""
    from kitti_lang.waypoint.dataset import parse_world

    for w in worlds:
        parse_world(w)
    refuse_test_worlds(worlds, what, "checkpoint selection (wgn eval --select)", sequences)


def clean_worlds(worlds) -> list[str]:
    """The selection worlds built under the clean profile (no ``@profile`` suffix, or ``@clean``)."""
    from kitti_lang.config import split_world

    return [w for w in worlds if split_world(w)[1] in (None, "clean")]


def default_selection_worlds(sequences=None) -> list[str]:
    return validation_worlds(sequences)


def _pooled(rows: dict, key: str) -> dict:
    """{yaw: (correct, n)} pooled over worlds from the per-world tables ``key`` (yaw -> (acc %, dist, n))."""
    out: dict = {}
    for w in rows.values():
        for yaw, (acc, _, n) in w[key].items():
            c, m = out.get(str(yaw), (0.0, 0))
            out[str(yaw)] = (c + acc / 100.0 * n, m + n)
    return out


def score(model_result: dict) -> dict:
    """Selection score of one model's evaluation results (``evaluate()['models'][name]``)."""
    rows = model_result["worlds"]
    dec = _pooled(rows, "by_yaw_decision")
    by_yaw = {y: (100.0 * c / n if n else float("nan")) for y, (c, n) in dec.items()}
    vals = [v for v in by_yaw.values() if not math.isnan(v)]
    allc = _pooled(rows, "by_yaw_all")
    c_all, n_all = sum(c for c, _ in allc.values()), sum(n for _, n in allc.values())
    return {"score": sum(vals) / len(vals) if vals else float("nan"), "decision_by_yaw": by_yaw,
            "all": 100.0 * c_all / n_all if n_all else float("nan"), "n_decision": sum(n for _, n in dec.values())}


def _step(x: float) -> int:
    return round(x / 0.05)


def select(results: dict, incumbent: str | None = None) -> dict:
    """Rank the models of ``results`` (``pipeline.evaluate`` output on selection worlds) by :data:`CRITERION`;
    with ``incumbent`` (a model name in ``results``), choose the best-ranked candidate that passes :data:`GATE`."""
    from kitti_lang.errors import ConfigError

    check_selection_worlds(results["worlds"])
    models = results["models"]
    scores = {name: score(m) for name, m in models.items()}
    ranked = sorted(scores, key=lambda k: (-_step(scores[k]["score"]), -scores[k]["all"]))
    out = {"criterion": CRITERION, "worlds": list(results["worlds"]), "scores": scores, "ranking": ranked,
           "chosen": ranked[0] if ranked else None}
    if incumbent is None:
        return out
    if incumbent not in models:
        raise ConfigError(f"--incumbent {incumbent}: not among the evaluated models ({', '.join(models)})")
    clean = clean_worlds(results["worlds"])
    if not clean:
        raise ConfigError("--incumbent: the gate compares on clean worlds, but every selection world has a realism "
                          "profile; add clean ones (e.g. 04,08,09,10)")
    gate = {n: score({"worlds": {w: models[n]["worlds"][w] for w in clean}}) for n in models}
    bar = _step(gate[incumbent]["score"])
    eligible = [n for n in ranked if n == incumbent or _step(gate[n]["score"]) >= bar]
    out.update({"gate": GATE, "incumbent": incumbent, "gate_worlds": clean,
                "gate_scores": {n: g["score"] for n, g in gate.items()},
                "eligible": eligible, "chosen": eligible[0]})
    return out


def incumbent_name(predictors: dict, path) -> str:
    """The name (in ``predictors``) of the checkpoint folder ``path``; a ConfigError when it is not among them."""
    from pathlib import Path

    from kitti_lang.errors import ConfigError

    want = Path(path).resolve()
    for name, p in predictors.items():
        if p.path is not None and Path(p.path).resolve() == want:
            return name
    raise ConfigError(f"--incumbent {path}: not one of the evaluated checkpoints (give it as --checkpoint too)")


def selection_record(results: dict, predictors: dict, results_path) -> dict:
    """What ``selection.json`` next to a shipped checkpoint holds: the selection (worlds, criterion, gate,
    scores), every candidate's checkpoint and training commands, the evaluation command and commit, and the
    chosen checkpoint's own earlier ``selection.json`` (``previous``). ``protocol_ok`` is false when that earlier
    record says the checkpoint was first chosen on test worlds: a re-selection on validation worlds does not
    make its test numbers clean."""
    import json
    from pathlib import Path

    from kitti_lang.provenance import portable_path

    sel = results["selection"]
    chosen = predictors[sel["chosen"]]
    prev_file = Path(chosen.path) / "selection.json" if chosen.path is not None else None
    prev = json.loads(prev_file.read_text()) if prev_file is not None and prev_file.is_file() else None
    ok = bool(prev.get("protocol_ok", True)) if prev else True
    cands = {}
    for name, p in predictors.items():
        rec = p.record or {}
        base = rec.get("init", {}).get("record", {})
        cands[name] = {"checkpoint": portable_path(p.path), "command": rec.get("command"),
                       "base_command": base.get("command"), "reproduce": rec.get("reproduce"),
                       "score": sel["scores"][name]["score"], "clean_score": sel.get("gate_scores", {}).get(name)}
    note = ("chosen on validation worlds only by the criterion and gate below"
            + ("" if ok else "; this checkpoint was first chosen on test worlds (see previous), so its test "
               "numbers stay not clean test numbers"))
    return {"worlds": sel["worlds"], "criterion": sel["criterion"], "gate": sel.get("gate"),
            "incumbent": sel.get("incumbent"), "gate_worlds": sel.get("gate_worlds"), "ranking": sel["ranking"],
            "eligible": sel.get("eligible"), "chosen": sel["chosen"], "chosen_checkpoint": portable_path(chosen.path),
            "candidates": cands, "command": results.get("command"), "git_commit": results.get("git_commit"),
            "results": portable_path(results_path), "protocol_ok": ok, "note": note, "previous": prev}
