"""CLI of the language stage: ``kitti-lang encode``, ``kitti-lang train nle``, ``kitti-lang nle-eval``.

torch is imported inside the command bodies only, so ``--help`` stays instant.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path
from typing import Optional

import typer

from kitti_lang.cli.common import command_line
from kitti_lang.cli.train_group import get_train_app
from kitti_lang.errors import DataError, KittiLangError

DEFAULT_TRAIN_OUT = Path("outputs/nle")
MAX_INSTRUCTION_CHARS = 2000  # as replay --instruction (kitti_lang.replay.run.MAX_INSTRUCTION_CHARS)
#: what --help says of encode's --fallback-below default: the value of encode.RULES_FALLBACK_BELOW (a test ties the
#: two), written here so that the CLI's start does not import the language stage
FALLBACK_DEFAULT = 0.995


def encode(
    texts: Optional[list[str]] = typer.Argument(None, help="Instructions, one per argument."),
    file: Optional[Path] = typer.Option(None, "--file", "-f", help="Read one instruction per line ('-' = stdin)."),
    as_json: bool = typer.Option(False, "--json", help='Write JSON lines {"instruction": ..., "encoding": [...]}.'),
    beam: int = typer.Option(1, "--beam", min=1, max=16, help="Beam size (1 = greedy)."),
    engine: str = typer.Option("model", "--engine", help="model (the seq2seq NLE) or rules (reference parser)."),
    checkpoint: Optional[Path] = typer.Option(None, "--checkpoint", help="Checkpoint folder (default: the packaged one)."),
    fallback_below: Optional[float] = typer.Option(
        None, "--fallback-below", min=0.0, max=1.0,
        help=f"Where the model's probability of its encoding is below this and the rule parser reads the instruction "
             f"otherwise, answer with the rule parser's encoding (0: never; default {FALLBACK_DEFAULT:g}, "
             f"chosen on the validation splits)."),
    model_alone: bool = typer.Option(False, "--model-alone", help="The model's own reading only: no rule fallback, "
                                     "no second whole-instruction reading (the refusal checks still use the "
                                     "rule parser)."),
) -> None:
    """Translate instructions into Table I tokens (L R NL NR TL TR TNL TNR), one line each.

    An instruction that names no behaviour, or more junction decisions than an encoding holds (15),
    gets an error line (an "error" key with --json) and the command exits with status 1 after all
    lines are written. With --json each encoded line also carries the rule parser's encoding,
    "disagrees_with_rules" (model and rule parser differ: worth a look), "model_confidence" and
    "encoding_from" ("model", or "rules" where the model was unsure; then "model_encoding" is the model's)."""
    if engine not in ("model", "rules"):
        raise KittiLangError(f"--engine {engine!r}: expected 'model' or 'rules'")
    items = list(texts or [])
    if file is not None:
        try:
            raw = sys.stdin.read() if str(file) == "-" else file.read_text(encoding="utf-8")
        except OSError as e:
            raise DataError(file, f"cannot read ({e.strerror or e})") from None
        except UnicodeDecodeError:
            raise DataError(file, "not a UTF-8 text file (one instruction per line expected)") from None
        items += [line.strip() for line in raw.splitlines() if line.strip()]
    if not items:
        raise KittiLangError('no instruction given; pass them as arguments (kitti-lang encode "take the '
                             'second left") or with --file FILE')
    for i, text in enumerate(items, 1):
        if len(text) > MAX_INSTRUCTION_CHARS:
            where = f"line {i} of {file}" if file is not None and i > len(texts or []) else f"instruction {i}"
            raise KittiLangError(f"{where} is {len(text):,} characters long; at most {MAX_INSTRUCTION_CHARS:,} "
                                 "are accepted (one drive's instruction)")
    from kitti_lang.language.encode import NaturalLanguageEncoder

    from kitti_lang.language.encode import RULES_FALLBACK_BELOW

    if model_alone:
        fallback_below = 0.0
    nle = NaturalLanguageEncoder.load(checkpoint, engine=engine, beam=beam,  # type: ignore[arg-type]
                                      fallback_below=RULES_FALLBACK_BELOW if fallback_below is None else fallback_below,
                                      vote_whole=not model_alone)
    results = nle.encode_many(items)
    failed = 0
    for r in results:
        if as_json:
            typer.echo(json.dumps(r.as_json(), ensure_ascii=False))
        elif r.ok:
            typer.echo(" ".join(r.encoding or ()))
        else:
            shown = r.instruction if len(r.instruction) <= 60 else r.instruction[:57] + "..."
            if r.error_kind == "too_long":
                typer.echo(f"error: instruction {shown!r} is too long ({r.error})")
            else:
                typer.echo(f"error: no driving behaviour found in {shown!r} ({r.error})")
        failed += not r.ok
    if failed:
        typer.secho(f"error: {failed} of {len(results)} instruction(s) refused (no driving behaviour, or too long)",
                    err=True, fg="red")
        raise typer.Exit(1)


def train_nle(
    out: Path = typer.Option(DEFAULT_TRAIN_OUT, "--out", "-o", help="Folder for nle.pt and config.json."),
    seed: Optional[int] = typer.Option(None, "--seed", help="Seed of corpus and training (default: the config's, 0)."),
    config: Optional[Path] = typer.Option(None, "--config", "-c", help="Training config (YAML/JSON, NLETrainConfig)."),
    paper: bool = typer.Option(False, "--paper", help="The paper's sizes: embedding 500, hidden 1024."),
    epochs: Optional[int] = typer.Option(None, "--epochs", min=1),
    threads: Optional[int] = typer.Option(None, "--threads", min=1, help="torch CPU threads (default: the config's, 1)."),
    max_steps: Optional[int] = typer.Option(None, "--max-steps", min=1, help="Stop after N updates (smoke test)."),
    evaluate: bool = typer.Option(True, "--eval/--no-eval", help="Evaluate the saved checkpoint afterwards."),
) -> None:
    """Train the Natural Language Encoder on the generated corpus (15,000 / 2,500 / 2,500 + held-out)."""
    from kitti_lang.language.corpus import CorpusConfig
    from kitti_lang.language.model import NLEModelConfig
    from kitti_lang.language.settings import NLETrainConfig, check_config_file

    cfg = check_config_file(config) if config is not None else NLETrainConfig()
    upd: dict = {}
    if seed is not None:
        upd["seed"] = seed
        upd["corpus"] = CorpusConfig(**(cfg.corpus.model_dump() | {"seed": seed}))
    if paper:
        upd["model"] = NLEModelConfig.paper()
    if epochs is not None:
        upd["epochs"] = epochs
    if threads is not None:
        upd["threads"] = threads
    if max_steps is not None:
        upd["max_steps"] = max_steps
    cfg = NLETrainConfig(**(cfg.model_dump() | {k: (v.model_dump() if hasattr(v, "model_dump") else v)
                                                  for k, v in upd.items()}))
    from kitti_lang.safeio import check_output_dir

    check_output_dir(out, "--out")  # before training: a checkpoint that cannot be saved is lost
    if (out / "config.json").exists() and not (out / "nle.pt").is_file():
        raise KittiLangError(f"--out {out}: holds a config.json that is not an NLE checkpoint's (no nle.pt); "
                             "training would overwrite it. Give a new folder")

    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    from kitti_lang.language.evaluate import evaluate_all
    from kitti_lang.language.train import train

    console = Console(stderr=True)
    console.print(f"training NLE: seed {cfg.seed}, model {cfg.model.embedding_dim}/{cfg.model.hidden_size} "
                  f"x{cfg.model.num_layers} {cfg.model.attention}, {cfg.epochs} epochs, {cfg.threads} threads -> {out}")
    with Progress(TextColumn("{task.description}"), BarColumn(), TextColumn("{task.completed}/{task.total}"),
                  TextColumn("{task.fields[info]}"), TimeElapsedColumn(), TimeRemainingColumn(),
                  console=console) as bar:
        task = bar.add_task("train", total=None, info="")

        def progress(d: dict) -> None:
            info = f"epoch {d['epoch']} loss {d['loss']:.4f}"
            if d["phase"] == "val":
                info += f" val EM {d['val_exact_match']:.4f}"
                bar.console.print(f"epoch {d['epoch']}: loss {d['loss']:.4f}, val exact match "
                                  f"{d['val_exact_match']:.4f}, {d['elapsed_s']:.0f} s")
            total = d["steps"] if cfg.max_steps is None else min(d["steps"], cfg.max_steps)
            bar.update(task, completed=d["step"], total=total, info=info)

        summary = train(cfg, out, progress, command=command_line())
    console.print(f"saved {out / 'nle.pt'} ({summary['parameters']:,} parameters, vocabulary {summary['vocab_size']}, "
                  f"weights {summary['chosen_weights']}, {summary['train_seconds']:.0f} s)")
    if evaluate:
        from kitti_lang.language.checkpoint import record_metrics

        metrics = evaluate_all(out)
        record_metrics(out, metrics)
        _print_eval(metrics, console)


def nle_eval(
    checkpoint: Optional[Path] = typer.Option(None, "--checkpoint", help="Checkpoint folder (default: the packaged one)."),
    beam: int = typer.Option(1, "--beam", min=1, max=16),
    as_json: bool = typer.Option(False, "--json", help="Print the metrics as JSON."),
    record: bool = typer.Option(False, "--record", help="Also store them in the checkpoint's config.json."),
    report: Optional[Path] = typer.Option(None, "--report", help="Write the report page (e.g. reports/nle.md)."),
    bench: Optional[Path] = typer.Option(None, "--bench", help="JSON of benchmarks/bench_nle.py --json, for the report."),
) -> None:
    """Exact match and token accuracy of the model and the rule parser, and their disagreement, per split
    (test, held-out templates, held-out constructions, long plans, no-behaviour, the paper's examples,
    hand-written v1 and v2), on the corpus regenerated from the checkpoint's config."""
    from kitti_lang.language.checkpoint import record_metrics
    from kitti_lang.language.encode import default_checkpoint_dir
    from kitti_lang.language.evaluate import evaluate_all

    ckpt = checkpoint or default_checkpoint_dir()
    if record:
        from kitti_lang.safeio import check_output_dir

        ck = Path(ckpt)
        if not ck.exists():
            raise DataError(ck, "checkpoint folder not found")
        check_output_dir(ck if ck.is_dir() else ck.parent, "--record (the checkpoint folder)", create=False)
        cfg_json = (ck if ck.is_dir() else ck.parent) / "config.json"
        if cfg_json.exists() and (not cfg_json.is_file() or not os.access(cfg_json, os.W_OK)):
            raise DataError(cfg_json, "--record: cannot write the metrics into this file")
    if report is not None:
        from kitti_lang.safeio import check_output_file

        check_output_file(report, "--report", (".md",))  # before the evaluation
    bench_data = None
    if bench is not None:
        try:
            bench_data = json.loads(bench.read_text())
        except (OSError, ValueError) as e:
            raise DataError(bench, f"cannot read the benchmark JSON ({e})") from None
    metrics = evaluate_all(ckpt, beam=beam)
    if record:
        record_metrics(ckpt, metrics)
    if report is not None:
        from kitti_lang.language.report import write_report

        meta = json.loads((Path(ckpt) / "config.json").read_text())
        write_report(metrics, meta, report, bench_data)
    if as_json:
        typer.echo(json.dumps(metrics, indent=2))
    else:
        from rich.console import Console

        _print_eval(metrics, Console())


def _print_eval(metrics: dict, console) -> None:
    from rich.table import Table

    t = Table(title=f"NLE evaluation ({metrics['checkpoint']}, beam {metrics['beam']})")
    for c in ("split", "n", "encoder exact", "encoder token acc", "model alone exact", "rules exact", "disagree",
              "by rules"):
        t.add_column(c, justify="right" if c != "split" else "left")
    for name, m in metrics["splits"].items():
        t.add_row(name, str(m["model"]["n"]), f"{100 * m['model']['exact_match']:.2f} %",
                  f"{100 * m['model']['token_accuracy']:.2f} %", f"{100 * m['model_alone']['exact_match']:.2f} %",
                  f"{100 * m['rules']['exact_match']:.2f} %", f"{100 * m['disagreement']:.2f} %",
                  f"{100 * m['answered_by_rules']:.2f} %")
    console.print(t)
    console.print(f"inference: {metrics['ms_per_instruction']:.3f} ms/instruction (batched, {metrics['threads']} thread)")


def register(app: typer.Typer) -> None:
    app.command("encode")(encode)
    app.command("nle-eval")(nle_eval)
    get_train_app(app).command("nle")(train_nle)
