"""`kitti-lang sweep` (Table VI) and `kitti-lang benchmark` (Tables IV/V)."""

from __future__ import annotations

import shlex
import sys
from pathlib import Path

import typer

from kitti_lang.cli.common import address_option, console, executor_option, progress_bar, root_option


def _csv_list(s: str) -> list[str]:
    return [x.strip() for x in s.split(",") if x.strip()]


def sweep_seqs(spec: str) -> list[str]:
    """``--seqs``: comma-separated ids, or ``all`` (every KITTI sequence in sequences.yaml, 00-21)."""
    if spec.strip() == "all":
        from kitti_lang.config import load_sequences

        return sorted(load_sequences().kitti)
    return _csv_list(spec)


def _command() -> str:
    return "kitti-lang " + " ".join(shlex.quote(a) for a in sys.argv[1:])


def register(app: typer.Typer) -> None:
    @app.command()
    def sweep(
        seqs: str = typer.Option("00,01,02,03", help="Sequences (real KITTI where present, else twins), or all "
                                  "(00-21; the twins of 11-21 follow SemanticKITTI's SuMa poses, not ground truth)."),
        angles: str = typer.Option("0,10,20,30,40,50,60", help="Heading perturbations (deg); each as +θ and −θ."),
        lateral: str = typer.Option("0,-1.5,1.5", help="Lateral offsets (m, + = left), a second axis."),
        models: str = typer.Option("cnn-d,ed,ed-nosem", help="Waypoint networks."),
        seeds: int = typer.Option(2, help="Placements of each decision point before its junction."),
        seed: int = typer.Option(0, help="Base seed of the placements."),
        jobs: int = typer.Option(1, help="Worker processes, or Ray tasks in flight (0: every CPU of the cluster); "
                                 "results are identical for any number."),
        executor: str = executor_option(),
        address: str = address_option(),
        root: Path = root_option(),
        out: Path = typer.Option(Path("reports"), help="Folder for table6.md, table6.csv, table6.png."),
    ) -> None:
        """Table VI: at every annotated decision point, perturb the pose, query the map, predict the
        waypoint and judge it (correct branch). Writes CSV, a Markdown table with the paper's row beside
        ours and 95 % confidence intervals, and a PNG plot.

        Example: kitti-lang sweep --seqs 00,01,02,03 --jobs 2
        """
        from kitti_lang.eval.report import sweep_markdown, sweep_plot
        from kitti_lang.eval.sweep import SweepSettings, run_sweep, summarise

        from kitti_lang.eval.parallel import check_executor

        check_executor(executor, address)
        st = SweepSettings(seqs=sweep_seqs(seqs), angles=[float(a) for a in _csv_list(angles)],
                           lateral=[float(a) for a in _csv_list(lateral)], models=_csv_list(models), seeds=seeds, seed=seed)
        with progress_bar() as prog:
            df, sources = run_sweep(st, jobs=jobs, root=str(root.resolve()) if root else None, progress=prog,
                                    executor=executor, address=address)
        for k, v in sources.items():
            from kitti_lang.synth.build import SUMA_NOTE

            suma = f"; {SUMA_NOTE}" if SUMA_NOTE in v.get("note", "") else ""
            console.print(f"sequence {k}: {v['kind']} at {v['root']}{suma}")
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
        from kitti_lang.eval.report import write_summary

        console.print(f"wrote {out / 'table6.md'}, {out / 'table6.csv'}, {out / 'table6.png'}, {write_summary(out)}")

    @app.command()
    def benchmark(
        towns: str = typer.Option("town1,town2", help="Towns from sequences.yaml."),
        models: str = typer.Option("cnn-d,ed,ed-nosem", help="Waypoint networks."),
        town_seed: int = typer.Option(None, help="Generate the towns from this seed instead (unseen towns)."),
        route_seed: int = typer.Option(0, help="Seed of the route generator."),
        jobs: int = typer.Option(1, help="Worker processes, or Ray tasks in flight (0: every CPU of the cluster); "
                                 "results are identical for any number."),
        executor: str = executor_option(),
        address: str = address_option(),
        out: Path = typer.Option(Path("reports"), help="Folder for tables4-5.md and tables4-5.csv."),
    ) -> None:
        """Tables IV/V: 40 one-turn, 20 two-turn and 10 three-turn routes per town, each with a natural-
        language instruction, driven by the full loop (NLE -> WGN -> RRT*) for every model.

        Example: kitti-lang benchmark --towns town1,town2 --jobs 2
        """
        from kitti_lang.eval.benchmark import BenchmarkSettings, run_benchmark, table
        from kitti_lang.eval.report import benchmark_markdown

        from kitti_lang.eval.parallel import check_executor

        check_executor(executor, address)
        st = BenchmarkSettings(towns=_csv_list(towns), models=_csv_list(models), town_seed=town_seed, route_seed=route_seed)
        import time

        t0 = time.perf_counter()
        with progress_bar() as prog:
            df, sources = run_benchmark(st, jobs=jobs, progress=prog, executor=executor, address=address)
        wall_s = time.perf_counter() - t0
        out.mkdir(parents=True, exist_ok=True)
        name = "tables4-5" if town_seed is None else f"tables4-5-seed{town_seed}"
        df.to_csv(out / f"{name}.csv", index=False)
        (out / f"{name}.md").write_text(benchmark_markdown(df, _command(), st.model_dump(mode="json"), sources, wall_s, jobs))
        console.print(f"{len(df)} episodes in {wall_s / 60:.1f} min")
        console.print(table(df).to_string(index=False))
        from kitti_lang.eval.report import write_summary

        console.print(f"wrote {out / (name + '.md')}, {out / (name + '.csv')}, {write_summary(out)}")
