"""`kitti-lang sweep` (Table VI) and `kitti-lang benchmark` (Tables IV/V)."""

from __future__ import annotations

from pathlib import Path

import typer

from kitti_lang.cli.common import address_option, command_line, console, csv_list, err_console, executor_option, integers, numbers, progress_bar, root_option


def _models(s: str) -> list[str]:
    from kitti_lang.errors import ConfigError
    from kitti_lang.waypoint.settings import MODEL_NAMES

    models = csv_list(s, "--models")
    bad = [m for m in models if m not in MODEL_NAMES]
    if bad:
        raise ConfigError(f"--models {s!r}: unknown model {bad[0]!r}; models are {', '.join(MODEL_NAMES)}")
    return models


def _jobs(jobs: int, executor: str = "local") -> int:
    from kitti_lang.errors import ConfigError

    if executor == "ray" and jobs == 0:
        return jobs  # Ray: every CPU of the cluster
    if jobs < 1:
        raise ConfigError(f"--jobs {jobs}: expected at least 1 worker process" + (" (or 0 with --executor ray: every CPU "
                                                                                  "of the cluster)" if executor == "ray" else ""))
    return jobs


def _settings(model, options: dict[str, str], **kw):
    """``model(**kw)``; a validation error becomes one line naming the option."""
    from pydantic import ValidationError

    from kitti_lang.errors import ConfigError

    try:
        return model(**kw)
    except ValidationError as e:
        err = e.errors()[0]
        field = str(err["loc"][0]) if err["loc"] else ""
        raise ConfigError(f"{options.get(field, field)} {kw.get(field)!r}: {err['msg']}") from None


def sweep_seqs(spec: str) -> list[str]:
    """``--seqs``: comma-separated ids, or ``all`` (every KITTI sequence in sequences.yaml, 00-21)."""
    if spec.strip() == "all":
        from kitti_lang.config import load_sequences

        return sorted(load_sequences().kitti)
    return csv_list(spec, "--seqs")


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
    annotations: Path = typer.Option(None, "--annotations", help="Route annotations: an NN.yaml file (with one "
                                     "sequence) or a folder of them (default: $KITTI_LANG_ANNOTATIONS, else the "
                                     "packaged ones)."),
    out: Path = typer.Option(Path("reports"), help="Folder for table6.md, table6.csv, table6.png."),
    label_noise: str = typer.Option("", "--label-noise", help="Realism axis: shares (0-1) of the map's "
                                    "class-boundary voxels given a neighbour's class, e.g. 0.1,0.3."),
    map_every: str = typer.Option("", "--map-every", help="Realism axis: maps from every n-th scan only, e.g. 2,4."),
    map_poses: str = typer.Option("", "--map-poses", help="Realism axis: maps registered with these pose sources "
                                  "instead of ground truth: kiss-icp (and/or semantickitti)."),
    profiles: str = typer.Option("", "--profiles", help="Realism profiles, e.g. clean,kitti: the sweep runs on the "
                                 "twins of each (default: $KITTI_LANG_PROFILE, else sequences.yaml), rows side by side."),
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
    from kitti_lang.eval.parallel import check_executor
    from kitti_lang.eval.report import write_summary
    from kitti_lang.eval.sweep import run_sweep, split_conditions
    from kitti_lang.safeio import check_output_dir

    check_executor(executor, address)
    st = _sweep_settings(seqs, angles, lateral, models, seeds, seed, label_noise, map_every, map_poses)
    _jobs(jobs, executor)
    from kitti_lang.eval.profiles import parse_profiles

    profs = parse_profiles(profiles, kind="twin")  # the sweep drives the twins of KITTI sequences only
    if len(profs) > 1 and (st.label_noise or st.map_every or st.map_poses):
        from kitti_lang.errors import ConfigError

        raise ConfigError(f"--profiles {profiles}: the realism axes (--label-noise, --map-every, --map-poses) "
                          "take one profile per run")
    check_output_dir(out, "--out")  # before any work
    from kitti_lang.eval.parallel import session
    from kitti_lang.eval.sweep import SWEEP_MODULES

    with progress_bar() as prog, session(executor, jobs, address, warm=SWEEP_MODULES):  # one Ray for all profiles
        df, sources = _per_profile(profs, lambda: run_sweep(
            st, jobs=jobs, root=str(root.resolve()) if root else None, progress=prog,
            annotations=str(annotations) if annotations else None, executor=executor, address=address))
    df, axes = split_conditions(df)
    _print_sources(sources)
    if df.empty:
        from kitti_lang.errors import KittiLangError

        raise KittiLangError(f"no decision point could be judged on {', '.join(st.seqs)}; nothing written to {out}")
    _write_table6(df, st, sources, out, profs)
    if axes is not None:
        _write_axes(df, axes, st, sources, out, root)
    console.print(f"wrote {out / 'table6.md'}, {out / 'table6.csv'}, {out / 'table6.png'}, {write_summary(out)}")


def _per_profile(profs: list[str], run, done=None):
    """``run()`` (a (DataFrame, sources) pair) under each realism profile: the rows with their ``profile``, the
    sources named with it (:func:`kitti_lang.eval.profiles.profiled_name`). ``done(df, sources)``, if given, is
    called with the rows so far after each profile but the last (a page written as each profile finishes)."""
    return _per_profile_many(profs, lambda: [run()], None if done is None else lambda parts: done(*parts[0]))[0]


def _per_profile_many(profs: list[str], run, done=None):
    """:func:`_per_profile` of a ``run()`` that returns a list of (DataFrame, sources) pairs (one per page):
    the list of those pairs over all profiles; ``done(pairs so far)``."""
    import pandas as pd

    from kitti_lang.eval.profiles import profiled_name, under_profile

    parts: list[list] = []
    sources: list[dict] = []
    for i, prof in enumerate(profs):
        with under_profile(prof):
            results = run()
        for k, (d, src) in enumerate(results):
            if k == len(parts):
                parts.append([])
                sources.append({})
            parts[k].append(d.assign(profile=prof))
            sources[k].update({profiled_name(name, prof): v for name, v in src.items()})
        if done is not None and i < len(profs) - 1:
            done([(pd.concat(p, ignore_index=True), dict(s)) for p, s in zip(parts, sources)])
    return [(pd.concat(p, ignore_index=True), s) for p, s in zip(parts, sources)]


def _sweep_settings(seqs, angles, lateral, models, seeds, seed, label_noise, map_every, map_poses):
    """The sweep's settings from its options; a bad value is one line naming the option."""
    from kitti_lang.eval.sweep import SweepSettings

    seq_ids = [f"{int(x):02d}" if x.isdigit() else x for x in sweep_seqs(seqs)]
    csv_list(",".join(seq_ids), "--seqs")  # 0 and 00 are the same sequence
    return _settings(SweepSettings, {"seqs": "--seqs", "angles": "--angles", "lateral": "--lateral", "models": "--models",
                                     "seeds": "--seeds", "seed": "--seed", "label_noise": "--label-noise",
                                     "map_every": "--map-every", "map_poses": "--map-poses"},
                     seqs=seq_ids, angles=numbers(angles, "--angles"), lateral=numbers(lateral, "--lateral"),
                     models=_models(models), seeds=seeds, seed=seed,
                     label_noise=numbers(label_noise, "--label-noise") if label_noise.strip() else [],
                     map_every=integers(map_every, "--map-every") if map_every.strip() else [],
                     map_poses=csv_list(map_poses, "--map-poses") if map_poses.strip() else [])


def _print_sources(sources: dict) -> None:
    from kitti_lang.synth.build import SUMA_NOTE

    for k, v in sources.items():
        suma = f"; {SUMA_NOTE}" if SUMA_NOTE in v.get("note", "") else ""
        console.print(f"sequence {k}: {v['kind']} at {v['root']}{suma}; annotations {v['annotations']['path']} "
                      f"({v['annotations']['origin']})")


def _write_table6(df, st, sources: dict, out: Path, profs: list[str]) -> None:
    """table6.csv / .md / .png of the clean map, and the accuracy per angle of each model on the console."""
    from kitti_lang.eval.report import sweep_markdown, sweep_plot
    from kitti_lang.eval.sweep import summarise
    from kitti_lang.safeio import atomic_path, atomic_write_text

    with atomic_path(out / "table6.csv") as tmp:
        df.to_csv(tmp, index=False)
    summ = summarise(df)
    n_points = {s: int(df[(df["seq"] == s) & (df["model"] == st.models[0])].groupby(["route", "waypoint"]).ngroups) for s in st.seqs}
    atomic_write_text(out / "table6.md", sweep_markdown(summ, command_line(), st.model_dump(mode="json"), sources, n_points))
    with atomic_path(out / "table6.png") as tmp:
        sweep_plot(summ, tmp)
    allrows = summ[summ["lateral_m"].isna()]
    for prof in profs:
        for model in st.models:
            g = allrows[(allrows["model"] == model) & (allrows["profile"] == prof)].sort_values("angle")
            console.print(f"{model:9s} {prof:12s} " + "  ".join(f"{int(a)}°: {acc:5.1f}" for a, acc in zip(g["angle"], g["acc"])))


def _write_axes(df, axes, st, sources: dict, out: Path, root: Path | None) -> None:
    """table6-axes.csv / .md of the realism axes, and their accuracy per angle on the console."""
    from kitti_lang.eval.report import axes_markdown
    from kitti_lang.eval.sweep import condition_notes, summarise_conditions
    from kitti_lang.safeio import atomic_path, atomic_write_text

    with atomic_path(out / "table6-axes.csv") as tmp:
        axes.to_csv(tmp, index=False)
    sc = summarise_conditions(df, axes)
    notes = condition_notes(st, str(root) if root else None)
    atomic_write_text(out / "table6-axes.md", axes_markdown(sc, command_line(), st.model_dump(mode="json"), sources, notes))
    for name in sc["map"].unique():
        for model in st.models:
            g = sc[(sc["map"] == name) & (sc["model"] == model)].sort_values("angle")
            console.print(f"{name:24s} {model:9s} " + "  ".join(f"{int(a)}°: {acc:5.1f}" for a, acc in zip(g["angle"], g["acc"])))
    console.print(f"wrote {out / 'table6-axes.md'}, {out / 'table6-axes.csv'}")


def benchmark(
    towns: str = typer.Option("town1,town2", help="Towns from sequences.yaml."),
    models: str = typer.Option("cnn-d,ed,ed-nosem", help="Waypoint networks."),
    town_seed: str = typer.Option("", help="Generate the towns from this seed instead (unseen towns); several, "
                                  "comma-separated, run in one pool of workers and give one page each."),
    route_seed: int = typer.Option(0, help="Seed of the route generator."),
    jobs: int = typer.Option(1, help="Worker processes, or Ray tasks in flight (0: every CPU of the cluster); "
                             "results are identical for any number."),
    executor: str = executor_option(),
    address: str = address_option(),
    out: Path = typer.Option(Path("reports"), help="Folder for tables4-5.md and tables4-5.csv."),
    profiles: str = typer.Option("", "--profiles", help="Realism profiles, e.g. clean,kitti: the towns of each "
                                 "(default: $KITTI_LANG_PROFILE, else sequences.yaml), rows side by side."),
) -> None:
    """Tables IV/V: 40 one-turn, 20 two-turn and 10 three-turn routes per town, each with a natural-
    language instruction, driven by the full loop (NLE -> WGN -> RRT*) for every model.

    Example: kitti-lang benchmark --towns town1,town2 --jobs 2
    """
    from kitti_lang.eval.benchmark import BenchmarkSettings, run_benchmarks, table
    from kitti_lang.eval.report import benchmark_markdown
    from kitti_lang.safeio import atomic_path, atomic_write_text, check_output_dir

    from kitti_lang.eval.parallel import check_executor

    check_executor(executor, address)
    seeds = integers(town_seed, "--town-seed") if town_seed.strip() else [None]
    sts = [_settings(BenchmarkSettings, {"towns": "--towns", "models": "--models", "town_seed": "--town-seed",
                                         "route_seed": "--route-seed"},
                     towns=csv_list(towns, "--towns"), models=_models(models), town_seed=seed, route_seed=route_seed)
           for seed in dict.fromkeys(seeds)]
    _jobs(jobs, executor)
    check_output_dir(out, "--out")  # before any work (the episodes take minutes)
    from kitti_lang.config import town_entry
    from kitti_lang.errors import ConfigError
    from kitti_lang.eval.benchmark import town_name

    for st in sts:
        for t in st.towns:
            if town_entry(town_name(st, t)) is None:
                raise ConfigError(f"--towns: {town_name(st, t)!r} is not a town of sequences.yaml (nor NAME-seedS of one)")
    import time

    from kitti_lang.eval.profiles import parse_profiles

    profs = parse_profiles(profiles)
    t0 = time.perf_counter()

    def write(st, df, sources, final: bool = True, run_episodes: int | None = None) -> None:
        """The page and its CSV with the rows so far: after each profile, so a stopped run keeps those done."""
        name = "tables4-5" if st.town_seed is None else f"tables4-5-seed{st.town_seed}"
        wall_s = time.perf_counter() - t0
        with atomic_path(out / f"{name}.csv") as tmp:
            df.to_csv(tmp, index=False)
        page = benchmark_markdown(df, command_line(), st.model_dump(mode="json"), sources, wall_s, jobs, run_episodes)
        if not final:
            left = [p for p in profs if p not in set(df["profile"])]
            page += (f"\n**Partial page:** written after profile(s) {', '.join(dict.fromkeys(df['profile']))}; "
                     f"{', '.join(left)} still running (the command rewrites this page when it ends).\n")
        atomic_write_text(out / f"{name}.md", page)
        if not final:
            err_console.print(f"wrote {out / (name + '.md')} with the rows of {', '.join(dict.fromkeys(df['profile']))}")
        else:
            console.print(f"wrote {out / (name + '.md')}, {out / (name + '.csv')}")

    from kitti_lang.eval.benchmark import EPISODE_MODULES
    from kitti_lang.eval.parallel import session

    with progress_bar() as prog, session(executor, jobs, address, warm=EPISODE_MODULES):  # one Ray for all profiles
        pages = _per_profile_many(profs, lambda: run_benchmarks(sts, jobs=jobs, progress=prog, executor=executor,
                                                                address=address),
                                  done=lambda parts: [write(st, *p, final=False) for st, p in zip(sts, parts)])
    wall_s = time.perf_counter() - t0
    for st, (d, s) in zip(sts, pages):
        write(st, d, s, run_episodes=sum(len(d) for d, _ in pages))
        console.print(table(d).to_string(index=False))
    console.print(f"{sum(len(d) for d, _ in pages)} episodes in {wall_s / 60:.1f} min")
    from kitti_lang.eval.report import write_summary

    console.print(f"wrote {write_summary(out)}")


def summary(
    out: Path = typer.Option(Path("reports"), "--out", help="Folder of the pages (table6.csv, tables4-5.csv, ...)."),
) -> None:
    """Rewrite summary.md from the tables and pages already in --out (sweep and benchmark also rewrite it).

    Example: kitti-lang summary
    """
    from kitti_lang.errors import DataError
    from kitti_lang.eval.report import write_summary

    if not out.is_dir():
        raise DataError(out, "no such folder of report pages")
    console.print(f"wrote {write_summary(out)}")


def register(app: typer.Typer) -> None:
    app.command()(sweep)
    app.command()(benchmark)
    app.command()(summary)
