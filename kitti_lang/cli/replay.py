"""`kitti-lang annotate` and `kitti-lang replay`."""

from __future__ import annotations

from pathlib import Path

import typer

from kitti_lang.cli.common import console, progress_bar, root_option, seq_option


def annotate(
    seq: str = typer.Option(None, "--seq", "-s", help="KITTI sequence 00-21 (its twin's road graph gives the junctions; "
                            "11-21 follow SuMa poses); with --check, default: every annotations/NN.yaml."),
    seed: int = typer.Option(0, help="Seed for route choice and wording."),
    out: Path = typer.Option(None, help="Output file (default: annotations/NN.yaml in the current folder; "
                                        "in a checkout's top folder, the packaged source)."),
    check: bool = typer.Option(False, "--check", help="Check committed annotation files instead of writing one: every "
                               "route drivable as written (each junction passage and each turn of the drive "
                               "between the start and the destination named by a token). Exit 1 on a problem."),
    file: Path = typer.Option(None, "--file", help="With --check: the annotation file to check (default: "
                              "the packaged annotations/NN.yaml)."),
) -> None:
    """Make route annotations (start/end frames, instruction, encoding, ground-truth waypoints) from
    the ground-truth trajectory and the twin's road graph: routes of 1-3 turns, plus straight routes past
    junctions where the drive hardly turns. Routes that are not drivable as written (a junction passage or a
    turn no token names; see kitti_lang/replay/drivable.py) are dropped and listed. Review the file before
    committing it.

    Example: kitti-lang annotate --seq 00;  kitti-lang annotate --check
    """
    if check:
        _check_annotations(seq, file)
        return
    if seq is None:
        typer.secho("error: --seq is required (or --check)", err=True, fg="red")
        raise typer.Exit(2)
    from kitti_lang.replay.annotate import make_annotations
    from kitti_lang.replay.annotations import save_annotations
    from kitti_lang.safeio import check_output_file

    if out is not None:
        check_output_file(out, "--out", (".yaml", ".yml"))  # before any work
    made = make_annotations(seq, seed)
    for rid, (encoding, problems) in made.dropped.items():
        console.print(f"[yellow]dropped[/yellow] {rid} ({' '.join(encoding)}): not drivable as written")
        for p in problems:
            console.print(f"  {p}")
    ann = made.annotations
    path = save_annotations(ann, out or Path("annotations") / f"{ann.seq}.yaml")
    for r in ann.routes:
        console.print(f"{r.id}  frames {r.start_frame}-{r.end_frame}  {r.length_m:6.0f} m  {' '.join(r.encoding):<16s} {r.instruction}")
    dropped = list(made.dropped)
    console.print(f"wrote {len(ann.routes)} routes to {path}" + (f" (dropped, not drivable: {', '.join(dropped)})" if dropped else "")
                  + f"; use them with: kitti-lang replay --seq {ann.seq} --annotations {path}")


def _check_annotations(seq: str | None, file: Path | None) -> None:
    """``annotate --check``: every route of the files drivable as written, else exit 1."""
    from kitti_lang.replay.annotate import check_file, files_to_check

    bad = total = 0
    for q, path in files_to_check(seq, file):
        ann, problems = check_file(q, path)
        total += len(ann.routes)
        routes = sorted({p.route for p in problems})
        bad += len(routes)
        console.print(f"{path}: {len(ann.routes) - len(routes)}/{len(ann.routes)} routes drivable as written")
        for p in problems:
            console.print(f"  {path}: {p}")
    console.print(f"{total - bad}/{total} routes drivable as written")
    if bad:
        raise typer.Exit(1)


def replay(
    seq: str = seq_option(),
    root: Path = root_option(),
    route: str = typer.Option(None, "--route", help="Route id from annotations/NN.yaml (default: all routes)."),
    annotations: Path = typer.Option(None, "--annotations", help="Route annotations: an NN.yaml file or a folder "
                                     "of them (default: $KITTI_LANG_ANNOTATIONS, else the packaged ones)."),
    all_routes: bool = typer.Option(False, "--all", help="Run every annotated route."),
    instruction: str = typer.Option(None, help="Your own instruction instead of an annotated route."),
    start_frame: int = typer.Option(None, help="With --instruction: frame the car starts at."),
    end_frame: int = typer.Option(None, help="With --instruction: frame of the destination."),
    model: str = typer.Option("cnn-d", help="Waypoint network: cnn-d, ed or ed-nosem."),
    poses: str = typer.Option("gt", help="Pose source for the map: gt, semantickitti or kiss-icp."),
    rerun: Path = typer.Option(None, "--rerun", help="Write a rerun recording (.rrd) of the replay."),
    out: Path = typer.Option(None, help="Output folder (default: outputs/replay/NN-<time>, with a 'latest' link)."),
    seed: int = typer.Option(0, help="Seed (planner sampling)."),
) -> None:
    """Drive annotated routes closed-loop: map query -> BEV -> waypoint network -> RRT* -> advance,
    with the token pointer moving as turns are executed. Uses the built-in twin when NN has no real
    scans, and says so. Prints a results table and writes results.csv, steps.csv, trajectory_<route>.csv
    and summary.json (config, seed, data source, start/end time); the README documents every column.
    --rerun adds a recording: `kitti-lang view RUN_DIR` opens it.

    Example: kitti-lang replay --seq 00 --rerun outputs/replay-00.rrd
    """
    from kitti_lang.replay.loop import ReplaySettings
    from kitti_lang.replay.run import ReplayRequest, replay as run_replay

    req = ReplayRequest(seq=seq, root=str(root) if root else None, route=route, all_routes=all_routes,
                        annotations=str(annotations) if annotations else None,
                        instruction=instruction, start_frame=start_frame, end_frame=end_frame, model=model,
                        poses=poses, rerun=str(rerun) if rerun else None, out=str(out) if out else None)
    with progress_bar() as prog:
        out_path, results = run_replay(req, ReplaySettings(seed=seed), progress=prog, say=console.print)
    print_results(results, f"replay of sequence {seq} with {model}")
    ok = sum(r.success for r in results)
    line = f"{ok}/{len(results)} routes succeeded; outputs in {out_path}"
    if rerun:
        line += f"; recording {rerun} (open it with: kitti-lang view {out_path})"
    console.print(line, highlight=False)


def register(app: typer.Typer) -> None:
    app.command()(annotate)
    app.command()(replay)


RESULT_HEADER = ("route", "success", "failure", "steps", "distance_m", "tokens", "consumed", "instruction")


def _result_cells(r) -> tuple[str, ...]:
    row = r.row()
    return (row["route"], "yes" if r.success else "no", row["failure"] or "-", str(row["steps"]),
            f"{row['distance_m']:.0f}", row["tokens"] or "-", row["tokens_consumed"], row["instruction"])


def print_results(results, title: str, out=None) -> None:
    """The results table. On a terminal wide enough: a rich table as wide as the terminal, the instruction
    wrapping between words. Elsewhere (a pipe, a CI log, a narrow terminal): plain aligned columns, one line
    per route, the instruction last and whole (never cut; only a terminal may wrap it)."""
    out = out or console
    rows = [_result_cells(r) for r in results]
    if out.is_terminal:
        from rich.table import Table

        t = Table(title=title)
        for c in RESULT_HEADER:
            if c == "instruction":
                t.add_column(c, min_width=24, overflow="fold")
            else:
                t.add_column(c, no_wrap=True, justify="right" if c in ("steps", "distance_m") else "left")
        for cells in rows:
            t.add_row(*cells)
        fixed = [max([len(h)] + [len(c[i]) for c in rows]) for i, h in enumerate(RESULT_HEADER[:-1])]
        need = sum(w + 2 for w in fixed) + (24 + 2) + len(RESULT_HEADER) + 1  # cells + padding, borders
        if need <= out.width:
            out.print(t, width=out.width)
            return
        # a terminal too narrow for the table: the plain columns, the instruction wrapped between words below
    widths = [max([len(h)] + [len(c[i]) for c in rows]) for i, h in enumerate(RESULT_HEADER[:-1])]
    lines = [title]
    for cells in [RESULT_HEADER] + rows:
        head = "  ".join(c.ljust(w) for c, w in zip(cells[:-1], widths)) + "  "
        lines += _wrapped(head, cells[-1], out.width) if out.is_terminal else [head + cells[-1]]
    for line in lines:
        out.print(line, markup=False, highlight=False, soft_wrap=True, crop=False)


def _wrapped(head: str, text: str, width: int) -> list[str]:
    """``head + text`` on a terminal ``width`` wide, ``text`` wrapped between words: beside ``head`` when 20 or
    more columns are left, else on lines of its own below, indented by 4 (a terminal would cut words)."""
    import textwrap

    if len(head) + len(text) <= width:
        return [head + text]
    if width - len(head) >= 20:
        parts = textwrap.wrap(text, width - len(head), break_long_words=False, break_on_hyphens=False)
        return [head + parts[0]] + [" " * len(head) + p for p in parts[1:]]
    return [head.rstrip()] + textwrap.wrap(text, max(20, width - 4), initial_indent="    ", subsequent_indent="    ",
                                           break_long_words=False, break_on_hyphens=False)
