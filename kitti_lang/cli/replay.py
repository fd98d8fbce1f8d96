"""`kitti-lang annotate` and `kitti-lang replay`."""

from __future__ import annotations

from pathlib import Path

import typer

from kitti_lang.cli.common import console, progress_bar, root_option, seq_option


def register(app: typer.Typer) -> None:
    @app.command()
    def annotate(
        seq: str = seq_option("KITTI sequence 00-21 (its twin's road graph gives the junctions; 11-21 follow SuMa poses)."),
        seed: int = typer.Option(0, help="Seed for route choice and wording."),
        out: Path = typer.Option(None, help="Output file (default: annotations/NN.yaml in the checkout)."),
    ) -> None:
        """Make route annotations (start/end frames, instruction, encoding, ground-truth waypoints) from
        the ground-truth trajectory and the twin's road graph: routes of 1-3 turns, plus straight routes past
        junctions where the drive hardly turns. Review the file before committing it.

        Example: kitti-lang annotate --seq 00
        """
        from kitti_lang.replay.annotations import (Annotations, annotations_dir, generate_routes, generate_skip_routes,
                                                   save_annotations)
        from kitti_lang.sources import open_sequence
        from kitti_lang.synth.roadgraph import RoadGraph

        with progress_bar() as prog:
            twin, info = open_sequence(seq, None, progress=prog)
        if info.kind == "kitti":
            from kitti_lang.synth.build import ensure_twin

            twin_root = ensure_twin(twin.seq)
        else:
            twin_root = twin.root
        graph = RoadGraph.load(twin_root / "sequences" / twin.seq / "roadgraph.json")
        xy = twin.velo2world("gt")[:, :2, 3]
        routes = generate_routes(twin.seq, xy, graph, seed=seed)
        if len(routes) < 3:  # a drive that hardly turns (01 is a motorway): add straight routes past junctions
            skips = generate_skip_routes(twin.seq, xy, graph, seed=seed)
            used = [(r.start_frame, r.end_frame) for r in routes]
            routes += [r for r in skips if all(r.end_frame < a or r.start_frame > b for a, b in used)][: 6]
            routes.sort(key=lambda r: r.start_frame)
        from kitti_lang.synth.build import twin_pose_note

        made_by = {"command": f"kitti-lang annotate --seq {twin.seq} --seed {seed}", "road_graph": str(twin_root),
                   "poses": "gt"}
        if twin_pose_note(twin.seq):  # 11-21: the twin's poses/NN.txt is SemanticKITTI's SuMa estimate
            made_by.update(poses="semantickitti", note=twin_pose_note(twin.seq))
        ann = Annotations(seq=twin.seq, made_by=made_by, routes=routes)
        path = save_annotations(ann, out or annotations_dir() / f"{twin.seq}.yaml")
        for r in routes:
            console.print(f"{r.id}  frames {r.start_frame}-{r.end_frame}  {r.length_m:6.0f} m  {' '.join(r.encoding):<16s} {r.instruction}")
        console.print(f"wrote {len(routes)} routes to {path}")

    @app.command()
    def replay(
        seq: str = seq_option(),
        root: Path = root_option(),
        route: str = typer.Option(None, "--route", help="Route id from annotations/NN.yaml (default: all routes)."),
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
        scans, and says so. Prints a results table and writes results.csv, steps.csv, trajectories and
        summary.json (config, seed, data source).

        Example: kitti-lang replay --seq 00 --rerun outputs/replay-00.rrd
        """
        from rich.table import Table

        from kitti_lang.replay.loop import ReplaySettings
        from kitti_lang.replay.run import ReplayRequest, replay as run_replay

        req = ReplayRequest(seq=seq, root=str(root) if root else None, route=route, all_routes=all_routes,
                            instruction=instruction, start_frame=start_frame, end_frame=end_frame, model=model,
                            poses=poses, rerun=str(rerun) if rerun else None, out=str(out) if out else None)
        with progress_bar() as prog:
            out_path, results = run_replay(req, ReplaySettings(seed=seed), progress=prog, say=console.print)
        t = Table(title=f"replay of sequence {seq} with {model}")
        for c in ("route", "instruction", "tokens", "success", "failure", "steps", "distance_m"):
            t.add_column(c, overflow="fold")
        for r in results:
            row = r.row()
            t.add_row(row["route"], row["instruction"], row["tokens"], "yes" if r.success else "no", row["failure"],
                      str(row["steps"]), f"{row['distance_m']:.0f}")
        console.print(t, width=max(console.width, 180))
        ok = sum(r.success for r in results)
        console.print(f"{ok}/{len(results)} routes succeeded; outputs in {out_path}" + (f"; recording {rerun}" if rerun else ""))
