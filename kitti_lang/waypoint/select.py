"""Checkpoint selection on validation worlds only: ``kitti-lang wgn eval --select``.

The protocol (sequences.yaml roles, :func:`kitti_lang.config.world_role`): candidates are compared on the
validation worlds (twins of 04, 08, 09, 10 and the towns of the validation seeds), never on a test world (twins
of 00-03, town2, test seeds), so that the test numbers reported afterwards were not used to choose.

Criterion, fixed before any candidate is seen: the decision accuracy (approach cases, branch in view) pooled over
the selection worlds at each yaw perturbation, averaged over the yaws (every angle of Table VI weighs the same);
ties (equal after rounding to 0.05 points) are broken by the pooled accuracy over all cases.
"""

from __future__ import annotations

import math

from kitti_lang.config import refuse_test_worlds, validation_worlds

CRITERION = ("mean over |yaw| of the decision accuracy pooled over the selection worlds (approach cases, branch "
             "in view); ties (equal at 0.05-point resolution) broken by the pooled accuracy over all cases")


def check_selection_worlds(worlds, what: str = "--worlds", sequences=None) -> None:
    """Refuse a selection that reads a test world (one-line ConfigError)."""
    refuse_test_worlds(worlds, what, "checkpoint selection (wgn eval --select)", sequences)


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


def select(results: dict) -> dict:
    """Rank the models of ``results`` (``pipeline.evaluate`` output on selection worlds) by :data:`CRITERION`."""
    check_selection_worlds(results["worlds"])
    scores = {name: score(m) for name, m in results["models"].items()}
    ranked = sorted(scores, key=lambda k: (-round(scores[k]["score"] / 0.05), -scores[k]["all"]))
    return {"criterion": CRITERION, "worlds": list(results["worlds"]), "scores": scores, "ranking": ranked,
            "chosen": ranked[0] if ranked else None}
