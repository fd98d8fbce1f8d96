"""``reports/realism.md``, ``realism.csv`` and ``realism.png``: the realism measurement of
:func:`kitti_lang.eval.realism.realism_summary` for one or more twin profiles against the same real frames.

The first profile is the baseline column (``clean``: the generator as it was before the KITTI-like profile),
so every later profile's distances stand beside today's."""

from __future__ import annotations

import csv
import json
import time
from pathlib import Path

import numpy as np

from kitti_lang.errors import KittiLangError

CSV_FIELDS = ("profile", "measure", "group", "statistic", "real", "twin", "distance", "distance_kind", "ks",
              "hist_l1", "iou", "l1", "summary")
GROUP_TITLES = {"scan": "Per scan", "single_scan": "Single-scan BEV (database of one scan on each side)",
                "map_bev": "Map BEV (one database of the labelled frames on each side, perturbed headings)",
                "occupancy": "Occupancy BEV (geometry-only databases of every frame, no labels)"}


def _fmt(v) -> str:
    if v is None:
        return "–"
    if isinstance(v, float):
        a = abs(v)
        return f"{v:,.0f}" if a >= 1000 else f"{v:.3f}" if a < 10 else f"{v:.2f}"
    return str(v)


def write_csv(results: dict[str, dict], path: Path) -> Path:
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS, extrasaction="ignore")
        w.writeheader()
        for profile, r in results.items():
            for m in r["measures"]:
                w.writerow({"profile": profile, **{k: ("" if m.get(k) is None else m.get(k)) for k in CSV_FIELDS[1:]}})
    return path


def markdown(results: dict[str, dict], info: dict) -> str:
    """The report page. ``info``: command, real (SourceInfo dict), twins {profile: root}, seq."""
    profiles = list(results)
    lines = _intro(results, info, profiles)
    lines += _targets(results, profiles)
    lines += _scenery_draws(results, profiles)
    lines += _road_iou_diagnostics(results, profiles)
    lines += _distances(results, profiles)
    lines += _method(results, info, profiles)
    return "\n".join(lines)


def _intro(results: dict[str, dict], info: dict, profiles: list[str]) -> list[str]:
    """The page's head: the real frames and the twins compared."""
    base = results[profiles[0]]
    fr = base["frames"]
    n_scan, lab = len(fr["scan"]), fr["labelled"]
    from kitti_lang.config import world_role
    from kitti_lang.eval.protocol import profile_words
    from kitti_lang.provenance import git_commit

    seq = info["seq"]
    head = ["> **What this page measures.** How far the digital twin's simulated scans and BEVs are from real KITTI "
            "scans at the same poses (no waypoint network is involved).", ">",
            f"> - **Data:** real KITTI {seq} ({world_role(seq)}) scans and the synthetic twin of KITTI {seq}.",
            f"> - **Realism profile:** {profile_words(', '.join(profiles))}.",
            f"> - **Seen by calibration:** the kitti profile's street parameters were calibrated on these real "
            f"scans of {seq} (frames 0-2 labelled): a {world_role(seq)} sequence; no network was trained, "
            "fine-tuned or selected on real scans.",
            f"> - **Commit:** `{git_commit() or 'unknown'}`.", ""]
    return [f"# Realism: real KITTI {info['seq']} vs its digital twin at the same poses", "", *head,
            f"Real scans: `{info['real']['root']}` ({info['real']['kind']}), sequence {info['seq']}: "
            f"**{n_scan} frames** ({_frames(fr['scan'])}) for the per-scan statistics"
            + (f" and the occupancy BEVs ({len(fr['occupancy'])} frames)" if fr["occupancy"] else "")
            + f", **{len(lab)} labelled frames** ({_frames(lab)}) for the semantic measures. These are few frames "
            "of one street (the approach to 00's first junction, about 85 m): the numbers describe that street, "
            "not KITTI at large, and the semantic measures rest on three scans.", "",
            "Twins: " + "; ".join(f"profile **{p}** at `{info['twins'][p]}`" for p in profiles)
            + ". Both sides use KITTI's ground-truth poses (the twin's `poses/00.txt` is a byte copy), the default "
            "BEV grid (0.25 m, 128 x 128, 26 m ahead) and the default map settings.", "",
            f"The first profile (**{profiles[0]}**) is the baseline: the distances of the generator before the "
            "KITTI-like work. Every distance is >= 0 and 0 when the twin's distribution equals the real one "
            "(the tests check that real vs real gives 0).", ""]


def _targets(results: dict[str, dict], profiles: list[str]) -> list[str]:
    """Issue 13's targets, met or not, per profile."""
    base = results[profiles[0]]
    lines = ["## Targets (issue 13)", "", "| target | " + " | ".join(profiles) + " |", "|---|" + "---|" * len(profiles)]
    for name in base["targets"]:
        t = base["targets"][name]
        cells = []
        for p in profiles:
            tp = results[p]["targets"].get(name)
            cells.append("–" if tp is None else f"{tp['value']:.3f} ({'met' if tp['met'] else 'not met'})")
        lines.append(f"| {name.replace('_', ' ')} {t['target']} | " + " | ".join(cells) + " |")
    return lines


def _scenery_draws(results: dict[str, dict], profiles: list[str]) -> list[str]:
    """The spread of the semantic measures over twins of other world seeds (``results[p]["draws"]``)."""
    draws = {p: results[p].get("draws") for p in profiles if results[p].get("draws")}
    if not draws:
        return []
    any_d = next(iter(draws.values()))
    seeds, lab = any_d["seeds"], any_d["frames"]
    lines = ["", "### How much of it is one street's scenery draw", "",
             f"The twin is one random draw of its profile's street (world seed {seeds[0]}). The same measures on twins "
             f"of world seeds {seeds[0]}-{seeds[-1]} ({len(seeds)} draws, built at the labelled frames {_frames(lab)} "
             "only; same poses, profile and settings): the first value is the twin's, then the mean and the range "
             "over the draws. A distance whose range spans both profiles' values says little about the profile on "
             "three scans.", "",
             "| measure | " + " | ".join(f"{p}: twin / mean [min, max]" for p in draws) + " |",
             "|---|" + "---|" * len(draws)]

    def cell(vals) -> str:
        v = np.asarray(vals, float)
        if not len(v) or np.all(np.isnan(v)):
            return "–"
        return f"{v[0]:.3f} / {np.nanmean(v):.3f} [{np.nanmin(v):.3f}, {np.nanmax(v):.3f}]"

    for name in any_d["targets"]:
        lines.append(f"| target value: {name.replace('_', ' ')} | "
                     + " | ".join(cell(d["targets"].get(name, [])) for d in draws.values()) + " |")
    for name in any_d["distances"]:
        lines.append(f"| distance: {name} | " + " | ".join(cell(d["distances"].get(name, [])) for d in draws.values()) + " |")
    from kitti_lang.eval.realism import TARGETS

    met = []
    for p, d in draws.items():
        for name, (_, op, bound) in TARGETS.items():
            v = np.asarray(d["targets"].get(name, []), float)
            if len(v):
                ok = int(np.sum(v >= bound if op == ">=" else v <= bound))
                met.append(f"{p}: {name.replace('_', ' ')} {op} {bound} in {ok} of {len(v)} draws")
    if met:
        lines += ["", "Targets over the draws: " + "; ".join(met) + "."]
    return lines


def _road_iou_diagnostics(results: dict[str, dict], profiles: list[str]) -> list[str]:
    """Why the single-scan road IoU stays low: IoU where both sides observed, and real-vs-real references."""
    lines: list[str] = []
    diag = {p: results[p].get("diagnostics") or {} for p in profiles}
    refs = next((d["references"] for d in diag.values() if d.get("references")), {})
    if any(d.get("road_iou_observed_both") is not None for d in diag.values()):
        lines += ["", "### Why the single-scan road IoU stays low", "",
                  "A single scan samples the road ahead only along its rings, which lie 0.5 m apart at 10 m and 2 m at "
                  "20 m: a cell 0.25 m wide is hit on one side and missed on the other unless the two sensors see the "
                  "road at the same height and attitude to about a centimetre and 0.05 deg. Where both sides observed "
                  "a cell, they mostly agree on whether it is road. The references use the real scans alone: how "
                  "far the measure falls for a real scan against itself one frame on, or with its ground returns "
                  "moved as a sensor 2 cm higher or pitched 0.1 deg would see them: errors smaller than the "
                  "frame-to-frame changes of the real ground's height and slope under the sensor.", "",
                  "| | " + " | ".join(profiles) + " |", "|---|" + "---|" * len(profiles),
                  "| road IoU within the cells both sides observed | "
                  + " | ".join(_fmt(diag[p].get("road_iou_observed_both")) for p in profiles) + " |"]
        lines += [f"| reference, real vs real: {k} | " + " | ".join(_fmt(v) for _ in profiles) + " |" for k, v in refs.items()]
    planes = {p: diag[p].get("road_plane") for p in profiles}
    if any(planes.values()):
        def cell(p, f):
            return f(planes[p]) if planes[p] else "–"

        real = next(v["real"] for v in planes.values() if v)
        lines += ["", "The road under the sensor: a plane z = a + b x + c y fitted to each labelled scan's road returns "
                  f"3-25 m ahead (sensor frame, y to the left; mean over the frames): real a = {real[0]:.3f} m, "
                  f"b = {100 * real[1]:.2f} %, c = {100 * real[2]:.2f} %. The last row moves the twin's ground returns "
                  "along their rays onto that real plane, the rest of the twin unchanged: what giving the twin's road "
                  "the real road's height and tilt under the sensor does to the measure (both rows by direct "
                  "projection of the labelled returns, 2-40 m, as for the references).", "",
                  "| | " + " | ".join(profiles) + " |", "|---|" + "---|" * len(profiles),
                  "| twin road plane a (m), b, c | " + " | ".join(
                      cell(p, lambda v: f"{v['twin'][0]:.3f}, {100 * v['twin'][1]:.2f} %, {100 * v['twin'][2]:.2f} %")
                      for p in profiles) + " |",
                  "| road IoU, direct projection | " + " | ".join(
                      cell(p, lambda v: _fmt(v["road_iou_direct"])) for p in profiles) + " |",
                  "| road IoU, twin ground moved onto the real road plane | " + " | ".join(
                      cell(p, lambda v: _fmt(v["road_iou_twin_ground_on_real_plane"])) for p in profiles) + " |"]
    return lines


def _distances(results: dict[str, dict], profiles: list[str]) -> list[str]:
    """The table of every measure: real, each twin, and the distance between the distributions."""
    base = results[profiles[0]]
    lines: list[str] = []
    lines += ["", "## Distances", "",
              "| measure | statistic | real | " + " | ".join(f"twin {p}" for p in profiles) + " | distance between the "
              "distributions | " + " | ".join(f"distance, {p}" for p in profiles) + " |",
              "|---|---|---|" + "---|" * len(profiles) + "---|" + "---|" * len(profiles)]
    by_name = {p: {m["measure"]: m for m in results[p]["measures"]} for p in profiles}
    group = None
    for m in base["measures"]:
        if m["group"] != group:
            group = m["group"]
            lines.append(f"| **{GROUP_TITLES.get(group, group)}** | | |" + " |" * len(profiles) + " |" + " |" * len(profiles))
        name = m["measure"]
        twins = [_fmt(by_name[p].get(name, {}).get("twin")) for p in profiles]
        dists = [_fmt(by_name[p].get(name, {}).get("distance")) for p in profiles]
        lines.append(f"| {name} | {m['statistic']} | {_fmt(m['real'])} | " + " | ".join(twins) + f" | {m['distance_kind']} | "
                     + " | ".join(dists) + " |")
    return lines


def _method(results: dict[str, dict], info: dict, profiles: list[str]) -> list[str]:
    """One line per measure, the figure, how the measures are made and how the page was made."""
    from kitti_lang.provenance import git_commit, versions

    lines: list[str] = []
    lines += ["", "## One line per measure", ""]
    for p in profiles:
        lines += [f"### profile {p}", ""]
        lines += [f"- **{m['measure']}**: {m['summary']}" for m in results[p]["measures"]]
        lines.append("")
    lines += ["## Figure", "", "![real and twin BEVs](realism.png)", "",
              "Rows: the single-scan BEV and the map BEV (database of the labelled frames) at each labelled frame, and "
              "the occupancy BEV (geometry-only database of every frame) at three frames; columns: real, then each "
              "twin profile.", "",
              "## How the measures are made", "",
              "- Per scan: every return of every frame; W1 (Wasserstein-1) and KS from the pooled distributions "
              "(0.05 m and 0.002 bins), histogram L1 from 1 m / 0.02 bins. Points per scan and the share closer "
              "than 3 m compare the per-frame values (W1 over frames).",
              "- Rings: a real KITTI scan stores its points ring by ring, each counter-clockwise from azimuth 0, so "
              "the point order gives every return's ring exactly. A scan in another order that was cast from one "
              "origin (a simulator) has 64 sharp elevation clusters, one per laser: the ring is the cluster's rank. "
              "Otherwise the ring is the nearest of the 64 laser elevations measured on drive00's scans (real "
              "returns binned that way land a ring off about half the time: the lasers sit centimetres off the "
              "origin). The summary line says which method each side used.",
              "- Per-class point shares: SemanticKITTI ids of the labelled frames, L1 between share vectors (0..2).",
              "- BEV class shares: share of all 128 x 128 cells per channel, unlabelled (sidewalks, unseen) included; "
              "L1 between the two vectors (0..2). IoU per channel; a channel absent on both sides is left out.",
              "- Occupancy: geometry-only databases (`unlabelled_frames=geometry`: no label read, so nothing is "
              "dropped by class; moving objects of the real drive stay in its map); free = observed ground-level, "
              "occupied = anything 0.3 m above the road.",
              "- Nothing here selects or tunes anything on the test sequence 00: it compares sensor and scene "
              "statistics of its real scans with its twin's (issue 13's method: these are the only real scans).", "",
              "## How this was made", "", f"- command: `{info['command']}`", f"- date: {time.strftime('%Y-%m-%d %H:%M %Z')}",
              f"- git commit: {git_commit() or 'unknown'}",
              f"- versions: {', '.join(f'{k} {v}' for k, v in versions().items())}",
              "- seconds: " + ", ".join(f"{p} {results[p]['seconds']['total']:.0f}" for p in profiles),
              "- settings:", "", "```json", json.dumps(info.get("settings", {}), indent=1, default=str), "```", ""]
    return lines


def _frames(frames) -> str:
    from kitti_lang.eval.realism import _frames_txt

    return _frames_txt(frames) if len(frames) else "none"


def figure(results: dict[str, dict], path: Path, occupancy_frames: int = 3) -> Path:
    """Real and twin BEVs side by side (needs ``realism_summary(..., keep_bevs=True)``)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    from kitti_lang.bev.render import OCCUPANCY_COLOURS, label_rgb, occupancy_rgb, save_png
    from kitti_lang.data.labels import BEV_CHANNELS, CHANNEL_COLOURS

    profiles = list(results)
    if any("bevs" not in r for r in results.values()):
        raise KittiLangError("realism figure: the summaries hold no BEVs (call realism_summary with keep_bevs=True)")
    base = results[profiles[0]]["bevs"]
    rows = [("single_scan", i, "single scan") for i in range(len(base["single_scan"]))]
    rows += [("map_bev", i, "map") for i, p in enumerate(base["map_bev"]) if p.heading_deg == 0]
    occ = base["occupancy"]
    if occ:
        pick = np.unique(np.linspace(0, len(occ) - 1, occupancy_frames).round().astype(int))
        rows += [("occupancy", int(i), "occupancy") for i in pick]
    if not rows:
        raise KittiLangError("realism figure: no BEV to show")
    ncol = 1 + len(profiles)
    fig, axes = plt.subplots(len(rows), ncol, figsize=(2.3 * ncol + 1.6, 2.4 * len(rows)), dpi=100, squeeze=False)
    for r, (kind, i, what) in enumerate(rows):
        for c in range(ncol):
            pair = (base if c == 0 else results[profiles[c - 1]]["bevs"])[kind][i]
            img = pair.real if c == 0 else pair.twin
            rgb = occupancy_rgb(img) if kind == "occupancy" else label_rgb(img)
            ax = axes[r, c]
            ax.imshow(rgb, interpolation="nearest")
            ax.set_xticks([])
            ax.set_yticks([])
            if r == 0:
                ax.set_title("real" if c == 0 else f"twin ({profiles[c - 1]})", fontsize=9)
            if c == 0:
                ax.set_ylabel(f"{what}\nframe {pair.frame}", fontsize=8)
    handles = [Patch(facecolor=np.array(CHANNEL_COLOURS[n]) / 255, edgecolor="0.4", label=n.replace("_", " "))
               for n in BEV_CHANNELS]
    handles += [Patch(facecolor=np.array(v) / 255, edgecolor="0.4", label=f"occ. {k}") for k, v in OCCUPANCY_COLOURS.items()]
    fig.legend(handles=handles, loc="center right", fontsize=7, frameon=False)
    fig.tight_layout(rect=(0, 0, 1 - 1.5 / (2.3 * ncol + 1.6), 1))
    return save_png((fig, plt), path)


def write_report(results: dict[str, dict], out: Path, info: dict) -> dict[str, Path]:
    """realism.md, realism.csv and realism.png under ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = {"md": out / "realism.md", "csv": out / "realism.csv", "png": out / "realism.png"}
    write_csv(results, paths["csv"])
    figure(results, paths["png"])
    paths["md"].write_text(markdown(results, info))
    return paths
