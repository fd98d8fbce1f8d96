"""`kitti-lang annotate` and `kitti-lang replay`."""

from __future__ import annotations

from pathlib import Path

import typer

from kitti_lang.cli.common import console, progress_bar, root_option, seq_option


def register(app: typer.Typer) -> None:
    @app.command()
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
        from kitti_lang.errors import KittiLangError
        from kitti_lang.replay.annotations import (Annotations, annotations_dir, generate_routes, generate_skip_routes,
                                                   load_annotations, save_annotations)
        from kitti_lang.replay.drivable import check_annotations, check_route, twin_drive
        from kitti_lang.safeio import check_output_file

        if check:
            try:
                if file is not None:
                    import yaml

                    raw = yaml.safe_load(file.read_text()) if file.is_file() else None
                    name = seq or (raw or {}).get("seq")
                    if name is None:
                        raise KittiLangError(f"{file}: no such annotation file, or it names no seq")
                    files = [(str(name), file)]
                else:
                    seqs = [seq] if seq else sorted(p.stem for p in annotations_dir().glob("*.yaml"))
                    files = [(q, annotations_dir() / f"{q}.yaml") for q in seqs]
                bad = total = 0
                for q, path in files:
                    ann = load_annotations(q, path)
                    problems = check_annotations(ann)
                    total += len(ann.routes)
                    routes = sorted({p.route for p in problems})
                    bad += len(routes)
                    console.print(f"{path}: {len(ann.routes) - len(routes)}/{len(ann.routes)} routes drivable as written")
                    for p in problems:
                        console.print(f"  {path}: {p}")
            except KittiLangError as e:
                typer.secho(f"error: {e}", err=True, fg="red")
                raise typer.Exit(1)
            console.print(f"{total - bad}/{total} routes drivable as written")
            if bad:
                raise typer.Exit(1)
            return
        if seq is None:
            typer.secho("error: --seq is required (or --check)", err=True, fg="red")
            raise typer.Exit(2)
        from kitti_lang.synth.build import TWIN_SEQUENCES, twin_key

        seq = f"{int(seq):02d}" if seq.isdigit() else seq
        if seq not in TWIN_SEQUENCES:
            typer.secho(f"error: --seq {seq}: annotations are made for KITTI {TWIN_SEQUENCES[0]}-{TWIN_SEQUENCES[-1]} "
                        "(their twins' road graphs give the junctions)", err=True, fg="red")
            raise typer.Exit(1)
        if out is not None:
            check_output_file(out, "--out", (".yaml", ".yml"))  # before any work
        xy, graph = twin_drive(seq)  # the twin's road graph, derived as the twin build derives it (no scans needed)
        routes = generate_routes(seq, xy, graph, seed=seed)
        if len(routes) < 3:  # a drive that hardly turns (01 is a motorway): add straight routes past junctions
            skips = generate_skip_routes(seq, xy, graph, seed=seed)
            used = [(r.start_frame, r.end_frame) for r in routes]
            routes += [r for r in skips if all(r.end_frame < a or r.start_frame > b for a, b in used)][: 6]
            routes.sort(key=lambda r: r.start_frame)
        if not routes:
            raise KittiLangError(f"sequence {seq}: no route found along the drive (seed {seed}); nothing written")
        kept = []
        for r in routes:
            problems = check_route(r, xy, graph)
            if problems:
                console.print(f"[yellow]dropped[/yellow] {r.id} ({' '.join(r.encoding)}): not drivable as written")
                for p in problems:
                    console.print(f"  {p}")
            else:
                kept.append(r)
        dropped = [r.id for r in routes if r not in kept]
        if not kept:
            raise KittiLangError(f"sequence {seq}: none of the {len(routes)} routes found (seed {seed}) is drivable as "
                                 f"written ({', '.join(dropped)}); nothing written; try another --seed")
        from kitti_lang.synth.build import twin_pose_note

        made_by = {"command": f"kitti-lang annotate --seq {seq} --seed {seed}",
                   "road_graph": f"twin {seq}-{twin_key(seq, 10, 0)} (cache_dir()/twins)", "poses": "gt",
                   "check": "kitti_lang.replay.drivable.check_route", "dropped": dropped}
        if twin_pose_note(seq):  # 11-21: the twin's poses/NN.txt is SemanticKITTI's SuMa estimate
            made_by.update(poses="semantickitti", note=twin_pose_note(seq))
        ann = Annotations(seq=seq, made_by=made_by, routes=kept)
        path = save_annotations(ann, out or Path("annotations") / f"{seq}.yaml")
        for r in kept:
            console.print(f"{r.id}  frames {r.start_frame}-{r.end_frame}  {r.length_m:6.0f} m  {' '.join(r.encoding):<16s} {r.instruction}")
        console.print(f"wrote {len(kept)} routes to {path}" + (f" (dropped, not drivable: {', '.join(dropped)})" if dropped else "")
                      + f"; use them with: kitti-lang replay --seq {seq} --annotations {path}")

    @app.command()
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
        # a terminal too narrow for the table: the plain lines below, which the terminal wraps
    widths = [max([len(h)] + [len(c[i]) for c in rows]) for i, h in enumerate(RESULT_HEADER[:-1])]
    lines = [title]
    for cells in [RESULT_HEADER] + rows:
        lines.append("  ".join(c.ljust(w) for c, w in zip(cells[:-1], widths)) + "  " + cells[-1])
    for line in lines:
        out.print(line, markup=False, highlight=False, soft_wrap=True, crop=False)
