"""CLI of the waypoint stage: ``kitti-lang train wgn``, ``kitti-lang wgn dataset|eval|report|predict``.

torch is imported inside the command bodies only, so ``--help`` stays instant.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Optional

import typer

from kitti_lang.cli.common import address_option, command_line, console, err_console, executor_option, numbers, progress_bar
from kitti_lang.cli.train_group import get_train_app
from kitti_lang.errors import ConfigError, DataError

DEFAULT_EVAL_WORLDS = "town2,00,01,02,03"


def _split(spec: str | None) -> list[str]:
    return [s.strip() for s in (spec or "").split(",") if s.strip()]


def _load_config(path: Path):
    from kitti_lang.config import read_yaml, validate
    from kitti_lang.waypoint.settings import WgnSettings

    raw = read_yaml(path)
    if isinstance(raw, dict) and "settings" in raw:  # a checkpoint's config.json
        raw = raw["settings"]
    return validate(WgnSettings, raw or {}, path)


def _data_settings(data, opts: dict):
    """The dataset settings with the options given (``--poses``, ``--worlds``, ``--skew-*``, ``--seed``)."""
    sampling = {k: opts[k] for k in ("poses", "skew_share", "skew_min_deg") if opts.get(k) is not None}
    if sampling:
        data = data.model_copy(update={"sampling": data.sampling.model_copy(update=sampling)})
    if opts.get("worlds") is not None:
        data = data.model_copy(update={"worlds": tuple(_split(opts["worlds"]))})
    if opts.get("seed") is not None:
        data = data.model_copy(update={"seed": opts["seed"]})
    return data


def _settings(model: str, config: Path | None, opts: dict):
    """The training settings: ``--config`` (or the model's preset) with the options in ``opts`` applied (keys:
    the option names of ``train wgn``; None = not given), re-validated."""
    from kitti_lang.waypoint.settings import FinetuneSettings, WgnSettings, preset

    s = _load_config(config) if config else preset(model)
    if config and s.model.name != model:
        raise ConfigError(f"{config}: configures model {s.model.name!r}, but --model is {model!r}")
    upd = {"data": _data_settings(s.data, opts),
           "train": s.train.model_copy(update={k: opts[k] for k in ("epochs", "seed", "threads") if opts.get(k) is not None})}
    if opts.get("dense_width") is not None:
        upd["model"] = s.model.model_copy(update={"dense_width": opts["dense_width"]})
    if opts.get("finetune") is not None:
        upd["finetune"] = (s.finetune or FinetuneSettings()).model_copy(update={"worlds": tuple(_split(opts["finetune"]))})
    return WgnSettings.model_validate(s.model_copy(update=upd).model_dump())  # re-validate the edited settings


def _check_out(out: Path) -> None:
    """``--out`` of ``train wgn``, before training: a checkpoint that cannot be saved is lost."""
    from kitti_lang.safeio import check_output_dir

    check_output_dir(out, "--out")
    if out.is_dir() and any(out.iterdir()) and not ((out / "model.pt").is_file() and (out / "config.json").is_file()):
        raise ConfigError(f"--out {out}: the folder holds files that are not a waypoint checkpoint (model.pt, "
                          "config.json); saving replaces the whole folder, so it is refused. Give a new folder")


def _build_ahead(settings, jobs: int, executor: str, address: str | None) -> None:
    """With --jobs > 1 or Ray: build the training datasets of all worlds at once first (training then reads them)."""
    from kitti_lang.bev import BevSpec
    from kitti_lang.eval.builds import build_datasets, train_data_requests
    from kitti_lang.waypoint.pipeline import check_training_worlds

    check_training_worlds(settings.data.worlds, "--worlds")
    if settings.finetune is not None:
        check_training_worlds(settings.finetune.worlds, "--finetune")
    with progress_bar() as prog:
        build_datasets(train_data_requests(settings, BevSpec()), jobs, executor, address, prog)


def train_wgn(
    model: str = typer.Option("cnn-d", "--model", "-m", help="cnn-d (WGN CNN-Dense), ed (Baseline 2), ed-nosem (Baseline 1)."),
    finetune: Optional[str] = typer.Option(None, "--finetune", help="Fine-tune on these worlds after training, e.g. 05,06,07 (their twins)."),
    out: Optional[Path] = typer.Option(None, "--out", "-o", help="Checkpoint folder (default: outputs/wgn/<model>)."),
    config: Optional[Path] = typer.Option(None, "--config", "-c", help="Settings (YAML/JSON WgnSettings, or a checkpoint's config.json)."),
    init: Optional[Path] = typer.Option(None, "--init", help="Start from this checkpoint instead of training on the base worlds."),
    worlds: Optional[str] = typer.Option(None, "--worlds", help="Base training worlds, comma-separated (default: town1); "
                                         "town1-seedS is a town like town1 from seed S. Held-out worlds (role test in "
                                         "sequences.yaml: town2, 00-03, or a test town's seed) are refused."),
    poses: Optional[int] = typer.Option(None, "--poses", min=10, help="Base poses per world (default 8000; the paper used 4000)."),
    epochs: Optional[int] = typer.Option(None, "--epochs", min=1),
    seed: Optional[int] = typer.Option(None, "--seed", help="Seed of sampling, initialisation and batch order (default 0)."),
    dense_width: Optional[int] = typer.Option(None, "--dense-width", min=8, help="CNN-D dense width (the paper: 1024)."),
    threads: Optional[int] = typer.Option(None, "--threads", min=1, max=2, help="torch threads (default 1)."),
    skew_share: Optional[float] = typer.Option(None, "--skew-share", min=0.0, max=1.0,
                                               help="Share of the near-junction base poses drawn before skewed junctions "
                                                    "(an arm > --skew-min-deg off its chord; default 0: none). Base worlds only."),
    skew_min_deg: Optional[float] = typer.Option(None, "--skew-min-deg", min=0.0, max=90.0,
                                                 help="Arm skew (deg) that makes a junction skewed for --skew-share (default 15)."),
    jobs: int = typer.Option(1, "--jobs", help="Build the training datasets of several worlds at once first (processes "
                             "or Ray tasks); training then reads them from the cache. Same checkpoint."),
    executor: str = executor_option(),
    address: str = address_option(),
) -> None:
    """Train a waypoint network on the towns' BEVs (and fine-tune it on KITTI twins) into a checkpoint folder
    (model.pt, config.json, record.json).

    Example: kitti-lang train wgn --model cnn-d --finetune 05,06,07 --out kitti_lang/resources/models/wgn/cnn-d

    Several base towns: --worlds town1,town1-seed25 (sampled with seeds seed, seed+1, ...; recorded in config.json).
    """
    from kitti_lang.eval.parallel import check_executor
    from kitti_lang.waypoint.pipeline import train
    from kitti_lang.waypoint.settings import MODEL_NAMES

    if model not in MODEL_NAMES:
        raise ConfigError(f"--model {model!r}: expected one of {', '.join(MODEL_NAMES)}")
    settings = _settings(model, config, {"poses": poses, "epochs": epochs, "seed": seed, "dense_width": dense_width,
                                         "worlds": worlds, "finetune": finetune, "threads": threads,
                                         "skew_share": skew_share, "skew_min_deg": skew_min_deg})
    out = out or Path("outputs/wgn") / model
    _check_out(out)
    check_executor(executor, address)
    if jobs > 1 or executor == "ray":
        _build_ahead(settings, jobs, executor, address)
    with progress_bar() as prog:
        path = train(settings, out, init=init, progress=prog, log=lambda s: err_console.print(s), command=command_line())
    rec = json.loads((path / "record.json").read_text())
    console.print(f"[bold]checkpoint[/bold] {path} ({rec['total_seconds']:.0f} s; "
                  f"{sum(d['samples'] for d in rec['data'])} base samples from {', '.join(d['world'] for d in rec['data'])})")


def wgn_dataset(
    worlds: str = typer.Option("town1", "--worlds", help="Comma-separated towns / KITTI ids (their twins)."),
    poses: int = typer.Option(8000, "--poses", min=1, help="Base poses per world."),
    seed: int = typer.Option(0, "--seed"),
    yaws: Optional[str] = typer.Option(None, "--yaws", help="Evaluation layout: every base pose at each |yaw| (deg), e.g. 0,30,60."),
    jobs: int = typer.Option(1, "--jobs", help="Worlds sampled at once (processes or Ray tasks); same datasets."),
    executor: str = executor_option(),
    address: str = address_option(),
) -> None:
    """Build (or load from the cache) a waypoint dataset and print its summary."""
    from kitti_lang.bev import BevSpec
    from kitti_lang.eval.parallel import check_executor
    from kitti_lang.waypoint.dataset import cached_world_data, open_world
    from kitti_lang.waypoint.settings import LabelSettings, SamplingSettings

    check_executor(executor, address)
    st = SamplingSettings(poses=poses)
    yy = tuple(numbers(yaws, "--yaws")) if yaws else None
    if jobs > 1 or executor == "ray":
        from kitti_lang.eval.builds import build_datasets

        reqs = [(name, poses, st, LabelSettings(), BevSpec(), seed + k, yy, yy is None)
                for k, name in enumerate(_split(worlds))]
        with progress_bar() as prog:
            done = build_datasets(reqs, jobs, executor, address, prog)
        for r in done:
            console.print(f"[bold]{r['describe']}[/bold] {r['key']}: {json.dumps(r['summary'])} "
                          f"(built in {r['seconds']} s; {r['cache']})")
        return
    with progress_bar() as prog:
        for k, name in enumerate(_split(worlds)):
            w = open_world(name, progress=prog)
            d, key = cached_world_data(w, poses, st, LabelSettings(), BevSpec(), seed + k, yy, yy is None, prog)
            console.print(f"[bold]{w.describe()}[/bold] {key}: {json.dumps(d.summary())} "
                          f"(built in {d.meta.get('seconds')} s; {d.meta.get('cache')})")


def wgn_eval(
    models: str = typer.Option("cnn-d,ed,ed-nosem", "--models", help="Shipped models to evaluate (comma-separated)."),
    checkpoint: Optional[list[Path]] = typer.Option(None, "--checkpoint", help="Evaluate these checkpoint folders instead (repeatable)."),
    worlds: Optional[str] = typer.Option(None, "--worlds", help="Worlds to evaluate on (default: the test worlds "
                                         f"{DEFAULT_EVAL_WORLDS}; with --select: the validation worlds)."),
    poses: int = typer.Option(300, "--poses", min=1, help="Base poses per world (each at every yaw)."),
    yaws: str = typer.Option("0,10,20,30,40,50,60", "--yaws", help="|Yaw perturbations| in degrees."),
    out: Path = typer.Option(Path("outputs/wgn/eval.json"), "--out", "-o", help="Results JSON."),
    report: Optional[Path] = typer.Option(None, "--report", help="Also write the markdown report here (e.g. reports/wgn.md)."),
    title: Optional[str] = typer.Option(None, "--title", help="Heading of these results in the report."),
    no_snap: bool = typer.Option(False, "--no-snap", help="Also evaluate each CNN-D without road snapping "
                                 "(the network's own mean; an ablation, listed as '<name> (no snap)')."),
    select: bool = typer.Option(False, "--select", help="Choose among the models / checkpoints: evaluate on "
                                "validation worlds only (test worlds are refused), rank them by the fixed "
                                "criterion of kitti_lang/waypoint/select.py and record the choice in the results."),
    incumbent: Optional[Path] = typer.Option(None, "--incumbent", help="With --select: the shipped checkpoint "
                                             "(one of --checkpoint); another is chosen only if it is at least as "
                                             "good on the clean selection worlds (the gate in select.py)."),
    record: Optional[Path] = typer.Option(None, "--record", help="With --select: write the choice as a "
                                          "selection.json (criterion, scores, command, the chosen checkpoint's "
                                          "earlier selection) to this file."),
    jobs: int = typer.Option(1, "--jobs", min=1, help="Worlds evaluated at once (processes or Ray tasks), each "
                             "loading the same checkpoints; the same results as --jobs 1 (wall-time fields aside)."),
    executor: str = executor_option(),
    address: str = address_option(),
) -> None:
    """Branch accuracy and waypoint distance per model, world, token and yaw perturbation.

    Selection (choosing a checkpoint, an epoch, a setting): --select, on validation worlds only.
    Example: kitti-lang wgn eval --select --checkpoint outputs/wgn/a --checkpoint outputs/wgn/b --jobs 2 --out outputs/wgn/select.json
    """
    from kitti_lang.eval.parallel import check_executor
    from kitti_lang.eval.wgn_eval import evaluate_worlds, predictor_spec
    from kitti_lang.safeio import check_output_file
    from kitti_lang.waypoint.pipeline import load_predictors, save_results

    check_executor(executor, address)
    world_list = _eval_worlds(worlds, select)
    check_output_file(out, "--out", (".json",))  # before the evaluation
    if report:
        check_output_file(report, "--report", (".md",))
    if (incumbent or record) and not select:
        raise ConfigError("--incumbent and --record are options of --select")
    if record:
        check_output_file(record, "--record", (".json",))
    spec = predictor_spec(() if checkpoint else _split(models), checkpoint or (), no_snap)
    preds = load_predictors(*spec)
    with progress_bar() as prog:
        res = evaluate_worlds(spec, world_list, poses, tuple(int(v) for v in numbers(yaws, "--yaws")), jobs,
                              executor, address, prog, log=lambda s: err_console.print(s), predictors=preds)
    res["command"] = command_line()
    res["title"] = title
    if select:
        from kitti_lang.waypoint.select import incumbent_name, select as rank, selection_record

        res["selection"] = rank(res, incumbent_name(preds, incumbent) if incumbent else None)
        if record:
            record.write_text(json.dumps(selection_record(res, preds, out), indent=1) + "\n")
    save_results(res, out)
    if report:
        from kitti_lang.eval.wgn_report import write_report

        write_report([res], report)
    if select:
        _print_selection(res["selection"])
    console.print(f"results: {out}" + (f"; report: {report}" if report else ""))


def _eval_worlds(worlds: str | None, select: bool) -> list[str]:
    """``--worlds`` of ``wgn eval``: the test worlds by default; with --select validation worlds only."""
    if not select:
        return _split(worlds or DEFAULT_EVAL_WORLDS)
    from kitti_lang.waypoint.select import check_selection_worlds, default_selection_worlds

    world_list = _split(worlds) if worlds else default_selection_worlds()
    check_selection_worlds(world_list)
    return world_list


def _print_selection(sel: dict) -> None:
    console.print(f"selection on {', '.join(sel['worlds'])} ({sel['criterion']}):")
    for k, name in enumerate(sel["ranking"]):
        sc = sel["scores"][name]
        gate = (f"; clean worlds {sel['gate_scores'][name]:.2f}"
                + ("" if name in sel["eligible"] else ", below the incumbent: not eligible")) if "gate" in sel else ""
        console.print(f"  {k + 1}. {name}: {sc['score']:.2f} (all cases {sc['all']:.2f}; "
                      f"{sc['n_decision']} decision pairs{gate})" + ("  <- chosen" if name == sel["chosen"] else ""))


def wgn_report(
    results: list[Path] = typer.Argument(..., help="Results JSON files of `kitti-lang wgn eval`."),
    out: Path = typer.Option(Path("reports/wgn.md"), "--out", "-o"),
    bench: Optional[Path] = typer.Option(None, "--bench", help="JSON of benchmarks/bench_wgn.py --json to include."),
) -> None:
    """Write the markdown report from evaluation results."""
    from kitti_lang.eval.wgn_report import write_report
    from kitti_lang.safeio import check_output_file

    check_output_file(out, "--out", (".md",))
    res = [_read_json(p, "not a results JSON of `kitti-lang wgn eval`") for p in results]
    write_report(res, out, bench=_read_json(bench, "not a JSON of benchmarks/bench_wgn.py --json") if bench else None)
    console.print(f"report: {out}")


def _read_json(path: Path, what: str):
    try:
        return json.loads(path.read_text())
    except OSError as e:
        raise DataError(path, e.strerror or str(e)) from None
    except (ValueError, UnicodeDecodeError):
        raise ConfigError(f"{path}: {what}") from None


def wgn_predict(
    seq: str = typer.Option(..., "--seq", "-s", help="KITTI id (its twin when no scans) or a town."),
    frame: int = typer.Option(..., "--frame", "-f", min=0, help="Recorded frame whose pose to use."),
    token: str = typer.Option(..., "--token", "-t", help="L R NL NR TL TR TNL TNR."),
    model: str = typer.Option("cnn-d", "--model", "-m"),
    dyaw: float = typer.Option(0.0, "--dyaw", help="Yaw perturbation (degrees, + = left)."),
) -> None:
    """Predict one waypoint at a recorded pose (JSON)."""
    import math

    from kitti_lang.mapdb import MapDB, perturb
    from kitti_lang.sources import open_sequence
    from kitti_lang.waypoint.predictor import WaypointPredictor

    wgn = WaypointPredictor.load(model)
    with progress_bar() as prog:
        sq, info = open_sequence(seq, progress=prog)
        db = MapDB.for_sequence(sq, info, poses="gt", progress=prog)
    pose = perturb(db.frame_pose2d(frame), dyaw=math.radians(dyaw))
    bev = db.bev(*pose, wgn.spec) if wgn.input_kind == "semantic" else db.occupancy(*pose, wgn.spec)
    p = wgn.predict(bev, token)
    console.print_json(json.dumps({"source": info.as_dict(), "pose": pose, "token": token, "model": model,
                                   "waypoint_ego": p.waypoint_ego.round(3).tolist(), "sigma": p.sigma.round(3).tolist(),
                                   "scene": p.scene.as_dict()}))


def register(app: typer.Typer) -> None:
    get_train_app(app).command("wgn")(train_wgn)
    wgn = typer.Typer(help="Waypoint networks: datasets, evaluation, report, single predictions.", no_args_is_help=True)
    app.add_typer(wgn, name="wgn")
    wgn.command("dataset")(wgn_dataset)
    wgn.command("eval")(wgn_eval)
    wgn.command("report")(wgn_report)
    wgn.command("predict")(wgn_predict)
