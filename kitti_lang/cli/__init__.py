"""The ``kitti-lang`` command line: one typer app; the only place that prints and exits.

Each area registers its commands from its own module (``cli/data.py``, ``cli/synth.py``, ...). Heavy
imports (open3d, torch, ompl, rerun) happen inside the command bodies, so ``--help`` stays instant.
Library errors (:class:`kitti_lang.errors.KittiLangError`) become one line on stderr and exit code 1.
"""

from __future__ import annotations

import sys

import typer

app = typer.Typer(
    name="kitti-lang",
    help="Replay and evaluate language-conditioned driving on KITTI, SemanticKITTI and built-in digital twins.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

_REGISTERED = False


def _register() -> None:
    global _REGISTERED
    if _REGISTERED:
        return
    import importlib

    for name in ("data", "synth", "mapdb", "language", "waypoint", "replay", "view", "evaluate"):  # pipeline order
        try:
            mod = importlib.import_module(f"kitti_lang.cli.{name}")
        except ModuleNotFoundError as e:
            if e.name == f"kitti_lang.cli.{name}":
                continue  # that area is not built yet
            raise
        mod.register(app)
    _REGISTERED = True


def main(argv: list[str] | None = None) -> None:
    from kitti_lang.errors import KittiLangError

    _register()
    try:
        app(args=argv, standalone_mode=True)
    except KittiLangError as e:
        typer.secho(f"error: {e}", err=True, fg="red")
        sys.exit(1)
    except KeyboardInterrupt:
        typer.secho("interrupted", err=True)
        sys.exit(130)
