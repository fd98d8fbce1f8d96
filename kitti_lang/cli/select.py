"""`kitti-lang select-replay`: choose the replay's pointer / waypoint settings on validation worlds only."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Optional

import typer

from kitti_lang.cli.common import command_line, console, progress_bar
from kitti_lang.errors import KittiLangError


def select_replay(
    worlds: Optional[str] = typer.Option(None, "--worlds", help="Selection worlds, comma-separated (default: the "
                                         "validation twins 04, 08, 09, 10 and town1/town2 of the validation seeds); NAME@PROFILE "
                                         "drives a world under a realism profile (04@kitti, town1-seed7@clean), else "
                                         "the active profile. Test worlds are refused."),
    variants: Optional[str] = typer.Option(None, "--variants", help="Variants to compare (default: all of "
                                           "kitti_lang/eval/select_replay.py VARIANTS)."),
    model: str = typer.Option("cnn-d", "--model", help="Waypoint network."),
    town_routes: str = typer.Option("8,4,2", "--town-routes", help="Benchmark routes per town with 1, 2, 3 turns."),
    jobs: int = typer.Option(1, "--jobs", min=1, max=8, help="Worker processes (results identical for any value)."),
    out: Path = typer.Option(Path("outputs/selection/replay.json"), "--out", "-o", help="Results JSON."),
    report: Optional[Path] = typer.Option(None, "--report", help="Also write the markdown page here "
                                          "(e.g. reports/selection.md)."),
) -> None:
    """Drive the routes of the validation worlds with the current replay settings and each alternative, and
    choose the one with the most successful episodes. Never reads a test world.

    Example: kitti-lang select-replay --jobs 2 --report reports/selection.md
    """
    from kitti_lang.eval.select_replay import VARIANTS, check_worlds, run_selection
    from kitti_lang.provenance import git_commit, versions

    if worlds:
        wl = [w.strip() for w in worlds.split(",") if w.strip()]
    else:
        from kitti_lang.config import validation_worlds

        wl = validation_worlds()
    check_worlds(wl)
    vl = [v.strip() for v in variants.split(",")] if variants else list(VARIANTS)
    try:
        counts = {k + 1: int(n) for k, n in enumerate(town_routes.split(","))}
    except ValueError:
        raise KittiLangError(f"--town-routes {town_routes!r}: expected three integers like 8,4,2") from None
    with progress_bar() as prog:
        res = run_selection(wl, vl, model, counts, jobs, prog)
    res["command"] = command_line()
    res["git_commit"] = git_commit()
    res["versions"] = versions()
    from kitti_lang.synth.profiles import resolve_profile_name

    res["profile"] = resolve_profile_name()  # of the worlds named without @PROFILE
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(res, indent=1, default=str))
    if report:
        from kitti_lang.eval.select_report import write_selection_report

        write_selection_report(res, report)
    for v in vl:
        cells = "  ".join(f"{w} {c[0]}/{c[1]}" for w, c in res["table"][v].items())
        console.print(f"{v:16s} {res['totals'][v]:4d}  {cells}" + ("   <- chosen" if v == res["chosen"] else ""))
    console.print(f"results: {out}" + (f"; report: {report}" if report else ""))


def replay_report(
    seqs: str = typer.Option("00,01,02,03", "--seqs", help="KITTI ids whose annotated routes to drive."),
    models: str = typer.Option("cnn-d", "--models", help="Waypoint networks, comma-separated."),
    jobs: int = typer.Option(1, "--jobs", min=1, max=8, help="Worker processes (results identical for any value)."),
    out: Path = typer.Option(Path("reports/replay.md"), "--out", "-o", help="The markdown page."),
    profiles: str = typer.Option("", "--profiles", help="Realism profiles, e.g. clean,kitti: the routes are driven "
                                 "in the twins of each (default: $KITTI_LANG_PROFILE, else sequences.yaml)."),
) -> None:
    """Drive every annotated route of the test twins with the current (validation-selected) settings and write
    the page. A report of test numbers: nothing is chosen from it.

    Example: kitti-lang replay-report --jobs 2
    """
    from kitti_lang.eval.profiles import parse_profiles, under_profile
    from kitti_lang.eval.replay_report import run_replays, write_replay_report
    from kitti_lang.provenance import git_commit

    wl = [s.strip() for s in seqs.split(",") if s.strip()]
    res = []
    with progress_bar() as prog:
        for prof in parse_profiles(profiles, kind="twin"):
            with under_profile(prof):
                for m in [m.strip() for m in models.split(",") if m.strip()]:
                    res.append({**run_replays(wl, m, jobs, prog), "profile": prof})
    write_replay_report(res, out, command_line(), git_commit())
    out.with_suffix(".json").write_text(json.dumps(res, indent=1, default=str))
    for r in res:
        console.print(f"{r['model']} ({r['profile']}): {sum(x['success'] for x in r['rows'])}/{len(r['rows'])} routes")
    console.print(f"report: {out}")


def register(app: typer.Typer) -> None:
    app.command("select-replay")(select_replay)
    app.command("replay-report")(replay_report)
