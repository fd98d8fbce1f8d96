"""`kitti-lang sweep` (Table VI) and `kitti-lang benchmark` (Tables IV/V)."""

from __future__ import annotations

import shlex
import sys
from pathlib import Path

import typer

from kitti_lang.cli.common import console, progress_bar, root_option


def _csv_list(s: str) -> list[str]:
    return [x.strip() for x in s.split(",") if x.strip()]


def _command() -> str:
    return "kitti-lang " + " ".join(shlex.quote(a) for a in sys.argv[1:])


def register(app: typer.Typer) -> None:
    @app.command()
    def sweep(
        seqs: str = typer.Option("00,01,02,03", help="Sequences (real KITTI where present, else twins)."),
        angles: str = typer.Option("0,10,20,30,40,50,60", help="Heading perturbations (deg); each as +θ and −θ."),
        lateral: str = typer.Option("0,-1.5,1.5", help="Lateral offsets (m, + = left), a second axis."),
        models: str = typer.Option("cnn-d,ed,ed-nosem", help="Waypoint networks."),
        seeds: int = typer.Option(2, help="Placements of each decision point before its junction."),
        seed: int = typer.Option(0, help="Base seed of the placements."),
        jobs: int = typer.Option(1, help="Worker processes (results are identical for any number)."),
        root: Path = root_option(),
        annotations: Path = typer.Option(None, "--annotations", help="Route annotations: an NN.yaml file (with one "
                                         "sequence) or a folder of them (default: $KITTI_LANG_ANNOTATIONS, else the "
                                         "packaged ones)."),
        out: Path = typer.Option(Path("reports"), help="Folder for table6.md, table6.csv, table6.png."),
        label_noise: str = typer.Option("", "--label-noise", help="Realism axis: shares (0-1) of the map's "
                                        "class-boundary voxels given a neighbour's class, e.g. 0.1,0.3."),
        map_every: str = typer.Option("", "--map-every", help="Realism axis: maps from every n-th scan only, e.g. 2,4."),
        map_poses: str = typer.Option("", "--map-poses", help="Realism axis: maps registered with these pose sources "
                                      "instead of ground truth: kiss-icp (and/or semantickitti)."),
    ) -> None:
        """Table VI: at every annotated decision point, perturb the pose, query the map, predict the
        waypoint and judge it (correct branch). Writes CSV, a Markdown table with the paper's row beside
        ours and 95 % confidence intervals, and a PNG plot.

        Realism axes (--label-noise, --map-every, --map-poses) add map conditions, each varied alone beside
        the clean map; their rows go to table6-axes.csv / table6-axes.md, and table6.* hold the clean map's
        rows exactly as without them.

        Example: kitti-lang sweep --seqs 00,01,02,03 --jobs 2
        Example: kitti-lang sweep --jobs 2 --label-noise 0.1,0.3 --map-every 4 --map-poses kiss-icp
        """
        from kitti_lang.eval.report import sweep_markdown, sweep_plot
        from pydantic import ValidationError

        from kitti_lang.errors import ConfigError
        from kitti_lang.eval.sweep import SweepSettings, axes_markdown, run_sweep, split_conditions, summarise, summarise_conditions

        try:
            st = SweepSettings(seqs=_csv_list(seqs), angles=[float(a) for a in _csv_list(angles)],
                               lateral=[float(a) for a in _csv_list(lateral)], models=_csv_list(models), seeds=seeds,
                               seed=seed, label_noise=[float(x) for x in _csv_list(label_noise)],
                               map_every=[int(x) for x in _csv_list(map_every)], map_poses=_csv_list(map_poses))
        except (ValidationError, ValueError) as e:
            msg = e.errors()[0] if isinstance(e, ValidationError) else {"loc": ("option",), "msg": str(e)}
            raise ConfigError(f"sweep: {'.'.join(str(x) for x in msg['loc'])}: {msg['msg']}") from None
        with progress_bar() as prog:
            df, sources = run_sweep(st, jobs=jobs, root=str(root) if root else None, progress=prog,
                                    annotations=str(annotations) if annotations else None)
        df, axes = split_conditions(df)
        for k, v in sources.items():
            console.print(f"sequence {k}: {v['kind']} at {v['root']}; annotations {v['annotations']['path']} "
                          f"({v['annotations']['origin']})")
        out.mkdir(parents=True, exist_ok=True)
        df.to_csv(out / "table6.csv", index=False)
        summ = summarise(df)
        n_points = {s: int(df[(df["seq"] == s) & (df["model"] == st.models[0])].groupby(["route", "waypoint"]).ngroups) for s in st.seqs}
        (out / "table6.md").write_text(sweep_markdown(summ, _command(), st.model_dump(mode="json"), sources, n_points))
        sweep_plot(summ, out / "table6.png")
        allrows = summ[summ["lateral_m"].isna()]
        for model in st.models:
            g = allrows[allrows["model"] == model].sort_values("angle")
            console.print(f"{model:9s} " + "  ".join(f"{int(a)}°: {acc:5.1f}" for a, acc in zip(g["angle"], g["acc"])))
        if axes is not None:
            axes.to_csv(out / "table6-axes.csv", index=False)
            sc = summarise_conditions(df, axes)
            from kitti_lang.eval.sweep import condition_notes

            notes = condition_notes(st, str(root) if root else None)
            (out / "table6-axes.md").write_text(axes_markdown(sc, _command(), st.model_dump(mode="json"), sources, notes))
            for name in sc["map"].unique():
                for model in st.models:
                    g = sc[(sc["map"] == name) & (sc["model"] == model)].sort_values("angle")
                    console.print(f"{name:24s} {model:9s} " + "  ".join(f"{int(a)}°: {acc:5.1f}" for a, acc in zip(g["angle"], g["acc"])))
            console.print(f"wrote {out / 'table6-axes.md'}, {out / 'table6-axes.csv'}")
        from kitti_lang.eval.report import write_summary

        console.print(f"wrote {out / 'table6.md'}, {out / 'table6.csv'}, {out / 'table6.png'}, {write_summary(out)}")

    @app.command()
    def benchmark(
        towns: str = typer.Option("town1,town2", help="Towns from sequences.yaml."),
        models: str = typer.Option("cnn-d,ed,ed-nosem", help="Waypoint networks."),
        town_seed: int = typer.Option(None, help="Generate the towns from this seed instead (unseen towns)."),
        route_seed: int = typer.Option(0, help="Seed of the route generator."),
        jobs: int = typer.Option(1, help="Worker processes (results are identical for any number)."),
        out: Path = typer.Option(Path("reports"), help="Folder for tables4-5.md and tables4-5.csv."),
    ) -> None:
        """Tables IV/V: 40 one-turn, 20 two-turn and 10 three-turn routes per town, each with a natural-
        language instruction, driven by the full loop (NLE -> WGN -> RRT*) for every model.

        Example: kitti-lang benchmark --towns town1,town2 --jobs 2
        """
        from kitti_lang.eval.benchmark import BenchmarkSettings, run_benchmark, table
        from kitti_lang.eval.report import benchmark_markdown

        st = BenchmarkSettings(towns=_csv_list(towns), models=_csv_list(models), town_seed=town_seed, route_seed=route_seed)
        import time

        t0 = time.perf_counter()
        with progress_bar() as prog:
            df, sources = run_benchmark(st, jobs=jobs, progress=prog)
        wall_s = time.perf_counter() - t0
        out.mkdir(parents=True, exist_ok=True)
        name = "tables4-5" if town_seed is None else f"tables4-5-seed{town_seed}"
        df.to_csv(out / f"{name}.csv", index=False)
        (out / f"{name}.md").write_text(benchmark_markdown(df, _command(), st.model_dump(mode="json"), sources, wall_s, jobs))
        console.print(f"{len(df)} episodes in {wall_s / 60:.1f} min")
        console.print(table(df).to_string(index=False))
        from kitti_lang.eval.report import write_summary

        console.print(f"wrote {out / (name + '.md')}, {out / (name + '.csv')}, {write_summary(out)}")
