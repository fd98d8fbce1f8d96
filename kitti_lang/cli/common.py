"""Shared CLI helpers: progress bars, frame ranges, console output, the command line for provenance."""

from __future__ import annotations

import shlex
import sys
from contextlib import contextmanager

import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from kitti_lang.errors import ConfigError, KittiLangError

console = Console(soft_wrap=True)
err_console = Console(stderr=True, soft_wrap=True)


def command_line() -> str:
    """The command as typed (``kitti-lang`` and the arguments, shell-quoted), recorded by every result."""
    return "kitti-lang " + " ".join(shlex.quote(a) for a in sys.argv[1:])


@contextmanager
def progress_bar():
    """Yields a callback ``(done, total, what)`` that drives a rich progress bar (one task per ``what``)."""
    prog = Progress(TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                    TimeRemainingColumn(), console=err_console, transient=False)
    tasks: dict[str, int] = {}

    def update(done: int, total: int, what: str) -> None:
        if not tasks:
            prog.start()  # started on first use: commands that need no bar print nothing extra
        if what not in tasks:
            tasks[what] = prog.add_task(what, total=total)
        prog.update(tasks[what], completed=done, total=total)

    try:
        yield update
    except BaseException:
        if tasks:  # a failed command leaves its one error line, not a half-full bar
            prog.live.transient = True
        raise
    finally:
        if tasks:
            prog.stop()


def parse_frames(spec: str | None) -> slice | None:
    """``A:B[:STEP]`` (B exclusive, either end may be empty) -> slice; None -> None."""
    if spec is None:
        return None
    parts = spec.split(":")
    if len(parts) not in (2, 3):
        raise KittiLangError(f"--frames {spec!r}: expected A:B or A:B:STEP, like 0:500:10")
    try:
        vals = [int(p) if p.strip() else None for p in parts]
    except ValueError:
        raise KittiLangError(f"--frames {spec!r}: A, B and STEP must be integers") from None
    if len(vals) == 3 and vals[2] is not None and vals[2] <= 0:
        raise KittiLangError(f"--frames {spec!r}: STEP must be positive")
    return slice(*vals)


def csv_list(s: str, option: str | None = None) -> list[str]:
    """Comma-separated items; with ``option``, an empty list or a repeated item is an error naming it."""
    items = [x.strip() for x in s.split(",") if x.strip()]
    if option is not None:
        if not items:
            raise ConfigError(f"{option} {s!r}: expected a comma-separated list, got nothing")
        dup = sorted({x for x in items if items.count(x) > 1})
        if dup:
            raise ConfigError(f"{option} {s!r}: {', '.join(dup)} given more than once")
    return items


def numbers(s: str, option: str) -> list[float]:
    """Comma-separated finite numbers of ``option`` (each given once)."""
    import math

    out = []
    for x in csv_list(s, option):
        try:
            v = float(x)
        except ValueError:
            raise ConfigError(f"{option} {s!r}: {x!r} is not a number") from None
        if not math.isfinite(v):
            raise ConfigError(f"{option} {s!r}: {x!r} is not a finite number")
        out.append(v)
    return out


def integers(s: str, option: str) -> list[int]:
    """Comma-separated whole numbers of ``option`` (each given once)."""
    out = []
    for x in numbers(s, option):
        if x != int(x):
            raise ConfigError(f"{option} {s!r}: {x:g} is not a whole number")
        out.append(int(x))
    return out


def seq_option(help: str = "KITTI sequence id (00-21) or a town name from sequences.yaml.") -> typer.Option:
    return typer.Option(..., "--seq", "-s", help=help)


def root_option() -> typer.Option:
    return typer.Option(None, "--root", help="KITTI data root (overrides $KITTI_ROOT and sequences.yaml).")


def executor_option() -> typer.Option:
    return typer.Option("local", "--executor", help="local: --jobs worker processes on this machine; ray: Ray tasks "
                        "(a private local Ray instance, or the cluster at --address). Same results either way.")


def address_option() -> typer.Option:
    return typer.Option(None, "--address", help="With --executor ray: the cluster to join (auto, HOST:PORT or "
                        "ray://HOST:PORT); default: start a local Ray instance for this command.")
