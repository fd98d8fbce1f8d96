"""Markdown reports and plots that record how they were made (command, config, seeds, versions, data)."""

from __future__ import annotations

import json
import time
from pathlib import Path

from kitti_lang.eval.paper import PAPER_NAMES, PAPER_TABLE_VI, PAPER_TABLES_IV_V
from kitti_lang.eval.profiles import profiled_name, row_label


def suma_lines(sources: dict) -> list[str]:
    """The provenance line for twins on SemanticKITTI's SuMa poses (11-21), which are not ground truth."""
    from kitti_lang.synth.build import SUMA_NOTE

    suma = [k for k, v in sources.items() if SUMA_NOTE in v.get("note", "")]
    return [f"- poses of the twins of {', '.join(suma)}: {SUMA_NOTE}"] if suma else []


def how_made(command: str, settings: dict, sources: dict) -> str:
    """The "How this was made" section of a report page: command, date, commit, data, versions, settings."""
    from kitti_lang.provenance import git_commit, versions
    from kitti_lang.waypoint.checkpoint import WGN_DIR_ENV, overrides

    over = overrides()
    from kitti_lang.provenance import portable_path

    kinds = sorted({s["kind"] for s in sources.values()})
    ann = [f"{k}: {a['path']} ({a['origin']}, sha256 {a['sha256']})" for k, v in sources.items()
           if (a := v.get("annotations"))]
    lines = ["## How this was made", "", f"- command: `{command}`", f"- date: {time.strftime('%Y-%m-%d %H:%M %Z')}",
             f"- git commit: {git_commit() or 'unknown'}",
             f"- data: {', '.join(kinds)} — " + "; ".join(f"{k}: {v['kind']} ({portable_path(v['root'])})"
                                                        for k, v in sources.items()),
             *(["- route annotations: " + "; ".join(ann)] if ann else []),
             *suma_lines(sources),
             f"- versions: {', '.join(f'{k} {v}' for k, v in versions().items())}",
             "- waypoint checkpoints: " + ("shipped" if not over else
                                           f"from ${WGN_DIR_ENV}: " + ", ".join(f"{m} {p}" for m, p in over.items())
                                           + " (others shipped)"),
             "- settings (seeds included):", "", "```json", json.dumps(settings, indent=1, default=str), "```", ""]
    return "\n".join(lines)


def _profiles(df) -> list[str]:
    """The realism profiles of a results table's rows, in order (empty: rows of older tables carry none)."""
    return list(dict.fromkeys(df["profile"])) if "profile" in df.columns else []


def _by_profile(df, profiles: list[str]):
    """(profile, rows) for each profile of ``profiles`` (one (None, df) when the table has no profile column)."""
    if not profiles:
        yield None, df
        return
    for p in profiles:
        yield p, df[df["profile"] == p]


def sweep_markdown(summary, command: str, settings: dict, sources: dict, n_points: dict) -> str:
    angles = sorted({int(a) for a in summary["angle"]})
    allrows = summary[summary["lateral_m"].isna()] if "lateral_m" in summary else summary
    head = "| | " + " | ".join(f"{a}°" for a in angles) + " |"
    sep = "|---|" + "---|" * len(angles)
    from kitti_lang.eval.protocol import caption, page_header

    worlds = list(sources)
    kinds = {k: v.get("kind") for k, v in sources.items()}
    profiles = _profiles(summary)
    lines = ["# Table VI: correct waypoints (%) under heading perturbation", "",
             *page_header(worlds, "the waypoint networks' branch accuracy at the annotated junctions of the "
                          "sequences below, the car placed before each junction with its heading perturbed (the "
                          "paper's Table VI protocol, on our worlds)", source_kinds=kinds,
                          profile=", ".join(profiles) or None,
                          paper="the paper's CNN-D on real KITTI (Table VI)"), "",
             f"Decision points: {', '.join(f'{k}: {v}' for k, v in n_points.items())} (annotated junctions of "
             "annotations/NN.yaml, each placed several times before the junction). Each angle is applied as +θ "
             "and −θ, at every lateral offset; a cell is the share of judged waypoints on the correct branch "
             "with its Wilson 95 % interval.", "", head, sep,
             "| paper CNN-D (real KITTI) | " + " | ".join(f"{PAPER_TABLE_VI.get(a, float('nan')):.1f}" for a in angles)
             + " |"]
    for model in sorted(allrows["model"].unique(), key=["cnn-d", "ed", "ed-nosem"].index):
        for prof, g in _by_profile(allrows[allrows["model"] == model], profiles):
            g = g.set_index("angle")
            cells = [f"{g.loc[a, 'acc']:.1f} [{g.loc[a, 'lo']:.1f}, {g.loc[a, 'hi']:.1f}] (n={int(g.loc[a, 'n'])})"
                     if a in g.index else "–" for a in angles]
            lines.append(f"| {row_label(f'{model} ({PAPER_NAMES.get(model, model)})', prof, profiles)} | "
                         + " | ".join(cells) + " |")
    lines += ["", caption(worlds, paper="the paper's CNN-D on real KITTI 00-03, not these worlds", source_kinds=kinds,
                          profile=", ".join(profiles) if profiles else None)]
    lines += ["", "## By lateral offset (CNN-D)", "", "| offset | " + " | ".join(f"{a}°" for a in angles) + " |",
              "|---|" + "---|" * len(angles)]
    if "lateral_m" in summary:
        lat = summary[(summary["model"] == "cnn-d") & summary["lateral_m"].notna()]
        for prof, gp in _by_profile(lat, profiles):
            for off in sorted(gp["lateral_m"].unique()):
                g = gp[gp["lateral_m"] == off].set_index("angle")
                lines.append(f"| {row_label(f'{off:+.1f} m', prof, profiles)} | "
                             + " | ".join(f"{g.loc[a, 'acc']:.1f}" for a in angles if a in g.index) + " |")
    lines += ["", "![Table VI plot](table6.png)", "", how_made(command, settings, sources)]
    return "\n".join(lines)


def sweep_plot(summary, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    allrows = summary[summary["lateral_m"].isna()] if "lateral_m" in summary else summary
    fig, ax = plt.subplots(figsize=(6, 4))
    a = sorted(PAPER_TABLE_VI)
    ax.plot(a, [PAPER_TABLE_VI[k] for k in a], "k--o", label="paper (real KITTI)")
    profiles = _profiles(allrows)
    for model in sorted(allrows["model"].unique()):
        for k, (prof, g) in enumerate(_by_profile(allrows[allrows["model"] == model], profiles)):
            g = g.sort_values("angle")
            # clipped at 0: at 100 % the Wilson upper bound comes out a hair below 1.0 (rounding), and matplotlib
            # refuses negative error bars
            yerr = [(g["acc"] - g["lo"]).clip(lower=0), (g["hi"] - g["acc"]).clip(lower=0)]
            ax.errorbar(g["angle"], g["acc"], yerr=yerr, marker="o" if k == 0 else "s", capsize=3,
                        linestyle="-" if k == 0 else ":",
                        label=row_label(f"{model} ({PAPER_NAMES.get(model, model)})", prof, profiles))
    ax.set_xlabel("heading perturbation (deg)")
    ax.set_ylabel("correct waypoints (%)")
    ax.set_ylim(0, 102)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120, format="png")
    plt.close(fig)


def benchmark_markdown(df, command: str, settings: dict, sources: dict, wall_s: float | None = None,
                       jobs: int | None = None, run_episodes: int | None = None) -> str:
    from kitti_lang.config import world_role
    from kitti_lang.eval.protocol import caption, page_header

    kinds = {k: v.get("kind") for k, v in sources.items()}
    towns = sorted(df["town"].unique())
    profiles = _profiles(df)
    worlds = list(sources) if profiles else towns
    lines = ["# Tables IV/V: route benchmark in procedural towns", "",
             *page_header(worlds, "closed-loop route following (instruction -> NLE -> waypoint network -> RRT*) in "
                          "procedural towns, the paper's Tables IV/V protocol on our worlds",
                          paper="the paper's results in CARLA Town1 / Town2 (Tables IV/V)",
                          profile=", ".join(profiles) or None), "",
             "Successes out of the routes with 1 / 2 / 3 turns (the paper: 40 / 20 / 10 per town). Every episode "
             "runs the full loop: NLE on the natural-language instruction, then the waypoint network and RRT* "
             "closed-loop on the town's map database. The last column is the paper's result in **CARLA** (Town1 / "
             "Town2, real-time simulation), not on these towns."
             + (" Each town has a block of rows per realism profile (" + ", ".join(profiles) + "), the same routes "
                "and instructions in each." if len(profiles) > 1 else ""), ""]
    for town in towns:
        base = town.split("-seed")[0]
        lines += [f"## {town} ({world_role(town)} town)", "",
                  "| model | 1 turn | 2 turns | 3 turns | all | paper, CARLA (1/2/3) |", "|---|---|---|---|---|---|"]
        g = df[df["town"] == town]
        for prof, gp in _by_profile(g, profiles):
            for model in ["cnn-d", "ed", "ed-nosem"]:
                gm = gp[gp["model"] == model]
                if gm.empty:
                    continue
                cells = []
                for t in (1, 2, 3):
                    gt = gm[gm["turns"] == t]
                    cells.append(f"{int(gt['success'].sum())}/{len(gt)}")
                paper = PAPER_TABLES_IV_V.get(base, {}).get(model)
                lines.append(f"| {row_label(f'{model} ({PAPER_NAMES[model]})', prof, profiles)} | " + " | ".join(cells) +
                             f" | {int(gm['success'].sum())}/{len(gm)} | {'/'.join(map(str, paper)) if paper else '-'} |")
        town_worlds = [profiled_name(town, p) for p in profiles] if profiles else [town]
        lines += ["", caption(town_worlds, paper=f"CARLA {base.capitalize()} (the paper), not this town" if base in
                              PAPER_TABLES_IV_V else None, source_kinds=kinds, profile=", ".join(profiles) or None)]
        for prof, gp in _by_profile(g, profiles):
            fails = gp[~gp["success"]].groupby(["model", "failure"]).size()
            where = f" ({prof})" if len(profiles) > 1 else ""
            if len(fails):
                lines += ["", f"Failure reasons{where}: " + "; ".join(f"{m}: {f} ×{n}" for (m, f), n in fails.items())]
                bad = gp[(~gp["success"]) & (gp["model"] == "cnn-d")]
                if len(bad):
                    lines += ["", f"CNN-D failures{where}: " + "; ".join(
                        f"{r.route} ({r.gt_tokens}: {r.failure}, waypoints {r.waypoints})" for r in bad.itertuples())]
        nle = g.drop_duplicates("route")
        lines += ["", f"NLE exact match on this town's instructions: {int(nle['nle_exact'].sum())}/{len(nle)}", ""]
    if wall_s is not None:
        shared = "" if not run_episodes or run_episodes == len(df) else \
            f" (the whole command, {run_episodes} episodes over several town seeds; {len(df)} on this page)"
        lines += [f"Wall time: {wall_s / 60:.1f} min for {run_episodes or len(df)} episodes"
                  + (f" with --jobs {jobs}" if jobs else "") + shared + ".", ""]
    lines += [how_made(command, settings, sources)]
    return "\n".join(lines)


def page_commit_words(page: Path) -> str:
    """'written at commit `abc1234`' from a report page's header (or its 'at commit' line), for the summary:
    its tables may come from pages older than the summary itself."""
    import re

    try:
        text = page.read_text()
    except OSError:
        return "not found"
    m = re.search(r"\*\*Commit:\*\* `([^`]+)`", text) or re.search(r"at commit `([0-9a-f]{7,40}[^`]*)`", text)
    return f"written at commit `{m.group(1)}`" if m else "commit not recorded on the page"


def write_summary(reports: Path) -> Path:
    """reports/summary.md from whatever reproduced tables exist there (rewritten by sweep and benchmark)."""
    import pandas as pd

    from kitti_lang.config import world_role
    from kitti_lang.eval.protocol import caption, page_header

    t6, t45 = reports / "table6.csv", reports / "tables4-5.csv"
    seeded = sorted([*reports.glob("tables4-5-seed*.csv"), *reports.glob("unseen/tables4-5-seed*.csv")],
                    key=lambda p: (len(p.stem), p.stem))
    seqs = sorted(f"{int(s):02d}" for s in pd.read_csv(t6)["seq"].unique()) if t6.is_file() else []
    towns = sorted(pd.read_csv(t45)["town"].unique()) if t45.is_file() else []
    seeded_towns = sorted({t for p in seeded for t in pd.read_csv(p)["town"].unique()})
    page_profiles = list(dict.fromkeys(p for f in (t6, t45) if f.is_file() for p in _profiles(pd.read_csv(f))))
    lines = ["# kitti-lang: reproduced results", "",
             *page_header([*seqs, *towns, *seeded_towns], "the reproduced tables in brief: Table VI (waypoint "
                          "branch accuracy under heading perturbation) and Tables IV/V (route benchmark), each "
                          "with its page", paper="real KITTI for Table VI, CARLA Town1 / Town2 for Tables IV/V",
                          profile=", ".join(page_profiles) or None), "",
             "Each table is written by a command that records how it was made (command, settings and seeds, "
             "versions, data source) at the bottom of its page. This page is rewritten by `kitti-lang sweep` "
             "and `kitti-lang benchmark` from their CSV files (each section names the commit of its page; the "
             "header's commit is this summary's).", ""]
    if t6.is_file():
        df = pd.read_csv(t6)
        lines += ["## Table VI (heading perturbation) — [table6.md](table6.md)", "",
                  f"From table6.csv; page {page_commit_words(reports / 'table6.md')}.", "",
                  "| model | " + " | ".join(f"{int(a)}°" for a in sorted(df['angle'].unique())) + " |",
                  "|---|" + "---|" * df["angle"].nunique(),
                  "| paper CNN-D (real KITTI) | " + " | ".join(f"{PAPER_TABLE_VI.get(int(a), float('nan')):.1f}"
                                                           for a in sorted(df['angle'].unique())) + " |"]
        profs = _profiles(df)
        for model, gm in df.groupby("model"):
            for prof, g in _by_profile(gm, profs):
                cells = [f"{100 * ga['correct'].mean():.1f}" for _, ga in g.groupby("angle")]
                lines.append(f"| {row_label(model, prof, profs)} | " + " | ".join(cells) + " |")
        lines += ["", caption(seqs, paper="the paper's CNN-D on real KITTI 00-03, not these worlds",
                              profile=", ".join(profs) or None), "",
                  f"Sequences: {', '.join(seqs)}; {len(df)} judged waypoints.", ""]
    if t45.is_file():
        df = pd.read_csv(t45)
        lines += ["## Tables IV/V (route benchmark) — [tables4-5.md](tables4-5.md)", "",
                  f"From tables4-5.csv; page {page_commit_words(reports / 'tables4-5.md')}.", "",
                  "| town | model | 1 turn | 2 turns | 3 turns | paper, CARLA |", "|---|---|---|---|---|---|"]
        profs = _profiles(df)
        for town, gt_ in df.groupby("town"):
            for prof, gp in _by_profile(gt_, profs):
                for model in [m for m in ("cnn-d", "ed", "ed-nosem") if m in set(gp["model"])]:
                    g = gp[gp["model"] == model]
                    cells = [f"{int(g[g['turns'] == t]['success'].sum())}/{int((g['turns'] == t).sum())}"
                             for t in (1, 2, 3)]
                    paper = PAPER_TABLES_IV_V.get(town.split("-seed")[0], {}).get(model)
                    lines.append(f"| {town} ({world_role(town)}) | {row_label(model, prof, profs)} | " + " | ".join(cells)
                                 + f" | {'/'.join(map(str, paper)) if paper else '-'} |")
        lines += ["", caption(towns, paper="the paper's results in CARLA Town1 / Town2, not these towns",
                              profile=", ".join(profs) or None), ""]
    if seeded:
        lines += ["## Route benchmark in towns of other seeds (never trained on; seeds 7, 11, 23: validation, 31, 42: test)", "",
                  "| town | model | 1 turn | 2 turns | 3 turns | page |", "|---|---|---|---|---|---|"]
        for p in seeded:
            df = pd.read_csv(p)
            link = p.relative_to(reports).with_suffix(".md").as_posix()
            for (town, model), g in df.groupby(["town", "model"]):
                cells = [f"{int(g[g['turns'] == t]['success'].sum())}/{int((g['turns'] == t).sum())}" for t in (1, 2, 3)]
                lines.append(f"| {town} | {model} | " + " | ".join(cells) + f" | [{link}]({link}) |")
        lines += ["", caption(seeded_towns), ""]
    lines += _full_eval_time(reports)
    for name, title in (("nle.md", "Natural Language Encoder"), ("wgn.md", "Waypoint networks"),
                        ("selection.md", "Selection on validation worlds"), ("replay.md", "Closed-loop replay")):
        if (reports / name).is_file():
            lines += [f"## {title} — [{name}]({name})", "", f"Page {page_commit_words(reports / name)}.", ""]
    from kitti_lang.safeio import atomic_write_text

    return atomic_write_text(reports / "summary.md", "\n".join(lines) + "\n")


def _full_eval_time(reports: Path) -> list[str]:
    """The summary's section on the measured full-evaluation time, from the record `benchmarks/bench_full_eval.py
    --record reports/bench-full-eval.md` writes beside its page (nothing when there is none)."""
    path = reports / "bench-full-eval.json"
    if not path.is_file():
        return []
    head = "## Full-evaluation time — [bench-full-eval.md](bench-full-eval.md)"
    try:
        r = json.loads(path.read_text())
        parts, total, target = r["parts"], float(r["total_s"]), float(r["target_s"])
        loads = [float(p["load"]) for p in parts]
        verdict = "met" if total <= target else "**NOT met**"
        text = (f"Table VI on 00-03 with the three models, Tables IV/V and the unseen-seed towns, one command after "
                f"the other: **{total / 60:.1f} min** on {r['cpus']} CPUs (`--jobs {r['jobs']}`, executor "
                f"{r['executor']}, profiles {r['profiles']}; load average {min(loads):.1f}-{max(loads):.1f}, the "
                f"machine shared; cache warm: {'yes' if r['cache_warm'] else 'no'}), measured by `{r['command']}` "
                f"at commit `{r['commit']}`, started {r['started']}; target <= {target / 60:.0f} min: {verdict}.")
        if r.get("cpu_s") is not None:
            text += (f" CPU time {float(r['cpu_s']):.0f} s: on 2 free cores no less than "
                     f"{float(r['cpu_s']) / 2 / 60:.1f} min.")
        if r.get("quick"):
            text += " **Quick run: not the full evaluation.**"
        rows = ["| part | wall s | CPU s | load |", "|---|---|---|---|"]
        rows += [f"| {p['part']} | {float(p['wall_s']):.1f} | {float(p['cpu_s']):.1f} | {float(p['load']):.1f} |"
                 for p in parts]
    except (OSError, ValueError, KeyError, TypeError) as e:
        return [head, "", f"_{path.name} cannot be read ({type(e).__name__}: {e}); rerun the benchmark._", ""]
    return [head, "", text, "", *rows, ""]


def axes_markdown(summary, command: str, settings: dict, sources: dict, notes: dict | None = None) -> str:
    """Table VI on degraded maps: one row per (map condition, model), the clean map first."""
    angles = sorted({int(a) for a in summary["angle"]})
    from kitti_lang.eval.protocol import page_header

    profiles = _profiles(summary)
    lines = ["# Table VI on degraded maps: correct waypoints (%) per map condition", "",
             *page_header(list(sources), "Table VI's branch accuracy with the map degraded along one realism axis at "
                          "a time", source_kinds={k: v.get("kind") for k, v in sources.items()},
                          profile=", ".join(profiles) or None, paper="the paper's CNN-D on real KITTI (Table VI)"), "",
             "The same decision points, perturbations and judge as `table6.md`; only the map the BEVs are read from "
             "changes, one realism axis at a time: **label noise** (a share of the voxels at class boundaries takes "
             "a neighbour's class), **map sparsity** (every n-th scan only), **KISS-ICP poses** (the map registered "
             "with KISS-ICP odometry; the car is placed in that map relative to its nearest scan, and judged in the "
             "true world).", "",
             "| map | model | " + " | ".join(f"{a}°" for a in angles) + " |", "|---|---|" + "---|" * len(angles),
             "| paper (KITTI) | CNN-D | " + " | ".join(f"{PAPER_TABLE_VI.get(a, float('nan')):.1f}" for a in angles) + " |"]
    for name in summary["map"].unique():
        for model in [m for m in ("cnn-d", "ed", "ed-nosem") if m in set(summary["model"])]:
            g = summary[(summary["map"] == name) & (summary["model"] == model)].set_index("angle")
            if g.empty:
                continue
            lines.append(f"| {name} | {model} | " + " | ".join(
                f"{g.loc[a, 'acc']:.1f} [{g.loc[a, 'lo']:.1f}, {g.loc[a, 'hi']:.1f}]" if a in g.index else "–"
                for a in angles) + " |")
    if notes:
        lines += ["", "Maps:", ""] + [f"- {k}: {v}" for k, v in notes.items()]
    lines += ["", how_made(command, settings, sources)]
    return "\n".join(lines)
