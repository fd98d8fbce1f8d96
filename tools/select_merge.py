"""Checkpoint selection from `kitti-lang wgn eval` results of the same checkpoints on disjoint validation world
sets (run in parallel to save wall time): merges them into one results file and applies the same rule as
`wgn eval --select --incumbent` (kitti_lang.waypoint.select: criterion, gate, refusal of test worlds), writing the
results JSON and the selection record.

    python tools/select_merge.py --incumbent kitti_lang/resources/models/wgn/cnn-d \
        --out outputs/wgn/select-cnn-d.json --record outputs/wgn/selection-cnn-d.json outputs/wgn/select-part*.json
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys


def merge(parts: list[dict]) -> dict:
    first = parts[0]
    out = {k: v for k, v in first.items() if k not in ("worlds", "models", "data", "command")}
    out["worlds"], out["data"], out["models"] = [], [], {}
    for p in parts:
        for k in ("base_poses_per_world", "yaws_deg", "seed", "labels"):
            if p[k] != first[k]:
                raise SystemExit(f"error: the parts differ in {k}")
        if set(p["models"]) != set(first["models"]):
            raise SystemExit("error: the parts evaluated different checkpoints")
        dup = set(out["worlds"]) & set(p["worlds"])
        if dup:
            raise SystemExit(f"error: worlds in two parts: {sorted(dup)}")
        out["worlds"] += p["worlds"]
        out["data"] += p.get("data", [])
        for name, m in p["models"].items():
            dst = out["models"].setdefault(name, {k: v for k, v in m.items() if k != "worlds"} | {"worlds": {}})
            dst["worlds"].update(m["worlds"])
    out["parts"] = [p.get("command") for p in parts]
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("parts", nargs="+")
    ap.add_argument("--incumbent", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--record", required=True)
    a = ap.parse_args()
    from kitti_lang.waypoint.pipeline import save_results
    from kitti_lang.waypoint.predictor import WaypointPredictor
    from kitti_lang.waypoint.select import incumbent_name, select, selection_record

    res = merge([json.loads(open(p).read()) for p in a.parts])
    preds = {}
    for name, m in res["models"].items():
        preds[name] = WaypointPredictor.load(path=m["checkpoint"])
    res["command"] = "python " + " ".join(shlex.quote(x) for x in sys.argv) + " (parts: " + "; ".join(
        f"`{c}`" for c in res["parts"]) + ")"
    res["selection"] = select(res, incumbent_name(preds, a.incumbent))
    save_results(res, a.out)
    with open(a.record, "w") as f:
        f.write(json.dumps(selection_record(res, preds, a.out), indent=1) + "\n")
    sel = res["selection"]
    for k, name in enumerate(sel["ranking"]):
        sc = sel["scores"][name]
        print(f"{k + 1}. {name}: {sc['score']:.2f} (all {sc['all']:.2f}; {sc['n_decision']} decision pairs; clean "
              f"worlds {sel['gate_scores'][name]:.2f}{'' if name in sel['eligible'] else ', not eligible'})"
              + ("  <- chosen" if name == sel["chosen"] else ""))


if __name__ == "__main__":
    main()
