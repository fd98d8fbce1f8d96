"""``reports/wgn.md`` from the results of ``kitti-lang wgn eval`` (and the inference benchmark's JSON).

Everything between ``<!-- notes:start -->`` and ``<!-- notes:end -->`` in an existing report is kept when
the report is regenerated (the hand-written analysis); the rest is made from the results.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from kitti_lang.eval.paper import PAPER_TABLE_VI
from kitti_lang.language.tokens import TOKENS

NOTES_RE = re.compile(r"<!-- notes:start -->.*?<!-- notes:end -->", re.S)
LABEL = {"cnn-d": "CNN-D (WGN)", "ed": "Baseline 2 (E-D)", "ed-nosem": "Baseline 1 (E-D, no semantics)"}


def _pooled(models_worlds: dict, worlds: list[str], key: str) -> dict:
    """Pool a per-world table {value: [acc, dist, n]} over worlds (count-weighted accuracy)."""
    acc: dict = {}
    for w in worlds:
        for v, (a, d, n) in models_worlds[w][key].items():
            s = acc.setdefault(v, [0.0, [], 0])
            s[0] += a * n
            s[1].append((d, n))
            s[2] += n
    out = {}
    for v, (a, ds, n) in acc.items():
        med = float(np.average([d for d, _ in ds], weights=[k for _, k in ds])) if n else float("nan")
        out[v] = (a / n if n else float("nan"), med, n)
    return out


def _label(name: str) -> str:
    suffix = " (no snap)" if name.endswith(" (no snap)") else ""
    base, _, path = name.removesuffix(suffix).partition("@")
    return LABEL.get(base, base) + (f" [{path}]" if path else "") + suffix


def _fmt(x, nd=1):
    return "–" if x is None or (isinstance(x, float) and np.isnan(x)) else f"{x:.{nd}f}"


def world_profile(name: str, built_as: str | None = None) -> str:
    """The realism profile of an evaluated world: the one it was built under, from the name its data record
    carries (``built_as``: ``04@kitti``; a name without a suffix there is clean, see
    :func:`kitti_lang.waypoint.dataset.world_name`), else its ``@profile`` suffix, else the profile it would be
    built under now (a twin of 00-21: sequences.yaml twin_profile; a town: synthetic_profile)."""
    from kitti_lang.config import load_sequences, split_world
    from kitti_lang.synth.profiles import resolve_profile_name

    if built_as is not None:
        return split_world(built_as)[1] or "clean"
    base, prof = split_world(name)
    return prof or resolve_profile_name(kind="twin" if base in load_sequences().kitti else "world")


def built_names(res: dict) -> dict[str, str]:
    """Evaluated world (as given to --worlds) -> the name of the world it was built as (its data record)."""
    data = res.get("data") or []
    if len(data) != len(res["worlds"]):
        return {}
    return {w: d.get("world", w) for w, d in zip(res["worlds"], data)}


def _groups(res: dict) -> list[tuple[str, list[tuple[str, list[str]]]]]:
    """Tables of a results file: each town, and the twins together; in each, one row set per realism profile
    (KITTI-like rows beside the clean ones): [(title, [(profile, worlds), ...]), ...]."""
    from kitti_lang.config import split_world

    towns: dict[str, dict[str, list[str]]] = {}
    twins: dict[str, list[str]] = {}
    built = built_names(res)
    for w in res["worlds"]:
        base = split_world(w)[0]
        if base.isdigit():
            twins.setdefault(world_profile(w, built.get(w)), []).append(w)
        else:
            towns.setdefault(base, {}).setdefault(world_profile(w, built.get(w)), []).append(w)
    g = [(t, list(per.items())) for t, per in towns.items()]
    if twins:
        bases = list(dict.fromkeys(split_world(w)[0] for ws in twins.values() for w in ws))
        g.append(("twins " + ", ".join(bases), list(twins.items())))
    return g


def _rows(names: list[str], per_profile: list[tuple[str, list[str]]]):
    """(row label, model name, worlds) of a table: every model, under each profile of the group."""
    several = len(per_profile) > 1
    for n in names:
        for prof, ws in per_profile:
            yield (_label(n) + (f" — {prof}" if several else ""), n, ws)


def _group_tables(models: dict, names: list[str], gname: str, per_profile, yaws, caption) -> list[str]:
    """The accuracy tables of one group of worlds (a town, or the twins), KITTI-like rows beside clean ones."""
    all_ws = [w for _, ws in per_profile for w in ws]
    profiles = ", ".join(p for p, _ in per_profile)
    L = [f"## Branch accuracy vs yaw perturbation: {gname} (decision cases, %; realism profile {profiles})", ""]
    L.append("| model | " + " | ".join(f"{y}°" for y in yaws) + " |")
    L.append("|---|" + "---|" * len(yaws))
    for label, n, ws in _rows(names, per_profile):
        t = _pooled(models[n]["worlds"], ws, "by_yaw_decision")
        L.append(f"| {label} | " + " | ".join(_fmt(t.get(str(y), t.get(y, (None,)))[0]) for y in yaws) + " |")
    L.append("| paper CNN-D, real KITTI (Table VI) | " + " | ".join(_fmt(PAPER_TABLE_VI.get(y)) for y in yaws) + " |")
    for prof, ws in per_profile:
        n0 = _pooled(models[names[0]]["worlds"], ws, "by_yaw_decision")
        L.append(f"| _pairs per column{' — ' + prof if len(per_profile) > 1 else ''}_ | "
                 + " | ".join(str(n0.get(str(y), n0.get(y, (0, 0, 0)))[2]) for y in yaws) + " |")
    L += ["", caption(all_ws, profile=profiles, paper="the paper's CNN-D on real KITTI 00-03 (other data, other "
                                                       "protocol)"), ""]
    L += ["In the junction (ego < 6 m before the centre), decision cases, %:", ""]
    L.append("| model | " + " | ".join(f"{y}°" for y in yaws) + " |")
    L.append("|---|" + "---|" * len(yaws))
    for label, n, ws in _rows(names, per_profile):
        if "by_yaw_in_junction" not in models[n]["worlds"][ws[0]]:
            continue
        t = _pooled(models[n]["worlds"], ws, "by_yaw_in_junction")
        L.append(f"| {label} | " + " | ".join(_fmt(t.get(str(y), t.get(y, (None,)))[0]) for y in yaws) + " |")
    L += ["", "All cases (incl. road ahead), % / median distance to the GT waypoint (m):", ""]
    L.append("| model | " + " | ".join(f"{y}°" for y in yaws) + " |")
    L.append("|---|" + "---|" * len(yaws))
    for label, n, ws in _rows(names, per_profile):
        t = _pooled(models[n]["worlds"], ws, "by_yaw_all")
        L.append(f"| {label} | " + " | ".join(
            f"{_fmt(t[k][0])} / {_fmt(t[k][1], 2)}" if (k := (str(y) if str(y) in t else y)) in t else "–"
            for y in yaws) + " |")
    L.append("")
    for key, title in (("by_token_decision_0", "0°"), ("by_token_decision_60", f"{max(yaws)}°")):
        L += [f"Per token, decision cases at {title} (% correct / median distance m / pairs):", ""]
        L.append("| model | " + " | ".join(TOKENS) + " |")
        L.append("|---|" + "---|" * len(TOKENS))
        for label, n, ws in _rows(names, per_profile):
            t = _pooled(models[n]["worlds"], ws, key)
            L.append(f"| {label} | " + " | ".join(
                f"{_fmt(t[k][0])} / {_fmt(t[k][1], 1)} / {t[k][2]}" if k in t else "–" for k in TOKENS) + " |")
        L.append("")
    return L


def write_report(results: list[dict], path: str | Path, bench: dict | None = None) -> Path:
    """The markdown page of ``results`` (``wgn eval`` JSONs) at ``path``: its header, one section per result,
    the inference times of ``bench`` and the hand-written notes kept from the page already there."""
    path = Path(path)
    old = path.read_text() if path.is_file() else ""
    m = NOTES_RE.search(old)
    notes = m.group(0) if m else "<!-- notes:start -->\n_(analysis to be written)_\n<!-- notes:end -->"
    from kitti_lang.eval.protocol import caption, page_header

    all_worlds = list(dict.fromkeys(w for res in results for w in res["worlds"]))
    commits = sorted({res.get("git_commit") for res in results if res.get("git_commit")})
    L: list[str] = ["# Waypoint Generation Network (CNN-D) and the two baselines", ""]
    built = {w: b for res in results for w, b in built_names(res).items()}
    profiles = ", ".join(dict.fromkeys(world_profile(w, built.get(w)) for w in all_worlds))
    L += page_header(all_worlds, "single-BEV waypoint accuracy of the waypoint networks (is the waypoint for each "
                     "token on the right branch's carriageway), per world and yaw perturbation, from map-database BEVs "
                     "at sampled poses", commit=", ".join(commits) or None, profile=profiles,
                     paper="the paper's CNN-D on real KITTI (Table VI)")
    L.append("")
    L.append("Generated by `kitti-lang wgn eval ... --report` / `kitti-lang wgn report` from the results below; "
             "the notes section is hand-written.")
    L.append("")
    for res in results:
        models = res["models"]
        names = list(models)
        L.append(f"# {res.get('title') or 'Results: ' + ', '.join(names)}")
        L.append("")
        L += _how_made(res)
        for gname, per_profile in _groups(res):
            L += _group_tables(models, names, gname, per_profile, res["yaws_deg"], caption)
        L += _scene_table(res)
    if bench:
        L += _bench_section(bench)
    L.append("## Notes")
    L.append("")
    L.append(notes)
    L.append("")
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(L))
    return path


def _how_made(res: dict) -> list[str]:
    """A result's "How these numbers were made": the command, the selection, the worlds and each model's training."""
    models = res["models"]
    L = ["## How these numbers were made", ""]
    L.append(f"- Evaluation: `{res.get('command', 'kitti-lang wgn eval')}`"
             + (f" at commit `{res['git_commit']}`" if res.get("git_commit") else ""))
    if res.get("selection"):
        sel = res["selection"]
        L.append(f"- Selection (`--select`, {sel['criterion']}): " + ", ".join(
            f"{_label(k)} {sel['scores'][k]['score']:.2f}" for k in sel["ranking"]) + f"; chosen: {_label(sel['chosen'])}")
    L.append(f"- Worlds (never trained on): {', '.join(res['worlds'])}; {res['base_poses_per_world']} base "
             f"poses per world, each at |yaw| = {', '.join(str(y) for y in res['yaws_deg'])} deg (random sign, on the "
             f"lane centre), seed {res['seed']}. BEVs queried from each world's map database "
             "(`MapDB.bev` / `MapDB.occupancy`), exactly as the replay queries them.")
    for d in res.get("data", []):
        L.append(f"  - `{d['world']}` ({d['source']}): {d['samples']} BEVs, dataset `{d['dataset_key']}`")
    for n in models:
        r = models[n]["record"]
        data = ", ".join(f"{d['world']} ({d['source']}, {d['samples']} BEVs, seed {d['seed']})" for d in (r.get("data") or []))
        ft = r.get("finetune")
        ftxt = f"; fine-tuned on {', '.join(ft['worlds'])} ({ft['seconds']:.0f} s)" if ft else ""
        steps = [c for c in r.get("reproduce") or [] if not c.startswith("#")]
        if steps:  # the record's commands to reproduce it from the tree (configs committed under configs/)
            how = ", then ".join(f"`{c}`" for c in steps)
        else:
            base = f"`{r['base_command']}`, then " if r.get("base_command") and r.get("base_command") != r.get("command") else ""
            how = f"{base}`{r.get('command')}`"
        L.append(f"- {_label(n)} (`{models[n]['checkpoint']}`): {how} — trained on "
                 f"{data}; training {_fmt(r.get('train_seconds'), 0)} s wall, 1 CPU thread{ftxt}; commit "
                 f"`{(r.get('git_commit') or '?')[:10]}`")
    L.append("")
    L.append("Correct = the waypoint lies on the right branch, on that road's carriageway (see "
             "`kitti_lang/waypoint/metrics.py`). **Decision** rows count only (pose, token) pairs whose ground-truth "
             "branch is in view (a turn, or straight through a visible junction) with the ego approaching the "
             "junction (at least 6 m before its centre: Table VI's decision points); **in junction** rows are the "
             "decision pairs closer than that, where a yaw offset from the approach road is a smaller offset from the "
             "crossing road and the travel direction is not recoverable from the map; **all** rows add the "
             "road-ahead cases.")
    L.append("")
    return L


def _scene_table(res: dict) -> list[str]:
    """The scene head's accuracy per model and world (what the replay's token pointer reads)."""
    models = res["models"]
    L = ["## Scene head (what the replay's token pointer reads)", ""]
    L.append("Accuracy at threshold 0.5 over all perturbations: junction in view (all BEVs); left / straight / right "
             "offered and traffic light (BEVs with a junction in view); median |error| of the junction's ego-x distance.")
    L.append("")
    L.append("| model | world | junction | left | straight | right | light | dist err (m) | BEVs |")
    L.append("|---|---|---|---|---|---|---|---|---|")
    for n in models:
        for w in res["worlds"]:
            s = models[n]["worlds"][w]["scene"]
            L.append(f"| {_label(n)} | {w} | " + " | ".join(
                _fmt(100 * s[k]) for k in ("junction", "left", "straight", "right", "traffic_light")) +
                f" | {_fmt(s['dist_err_m'], 2)} | {s['samples']} |")
    L.append("")
    return L


def _bench_section(bench: dict) -> list[str]:
    """Inference times of ``benchmarks/bench_wgn.py --json``."""
    L = ["## Inference time (CPU)", ""]
    L.append(f"`{bench.get('command', 'python benchmarks/bench_wgn.py')}` on {bench.get('machine', '?')}; "
             f"{bench.get('threads')} torch thread(s), {bench.get('runs')} runs after warm-up, one BEV and one "
             "token per call (the replay's call), including input encoding and post-processing.")
    L.append("")
    L.append("| model | min ms | median ms | p90 ms | 8 tokens, one BEV: median ms |")
    L.append("|---|---|---|---|---|")
    for n, b in bench["models"].items():
        L.append(f"| {LABEL.get(n, n)} | {_fmt(b['min_ms'], 2)} | {_fmt(b['median_ms'], 2)} | {_fmt(b['p90_ms'], 2)} | "
                 f"{_fmt(b.get('tokens8_median_ms'), 2)} |")
    L.append("")
    return L
