"""The ``kitti-lang`` command line: one typer app; the only place that prints and exits.

Each area registers its commands from its own module (``cli/data.py``, ``cli/synth.py``, ...). Heavy
imports (open3d, torch, ompl, rerun) happen inside the command bodies, so ``--help`` stays instant.
Library errors (:class:`kitti_lang.errors.KittiLangError`) become one line on stderr and exit code 1, for every
command, in one place (:class:`OneLineErrors`): commands do not catch them.
"""

from __future__ import annotations

import sys

import typer
from typer.core import TyperGroup


class OneLineErrors(TyperGroup):
    """The app's command group: a :class:`~kitti_lang.errors.KittiLangError` (or a settings validation error)
    raised by any command becomes ``error: <message>`` on stderr and exit code 1."""

    def invoke(self, ctx):
        from pydantic import ValidationError

        from kitti_lang.errors import KittiLangError

        try:
            return super().invoke(ctx)
        except KittiLangError as e:
            typer.secho(f"error: {e}", err=True, fg="red")
            raise typer.Exit(1) from None
        except ValidationError as e:
            typer.secho(f"error: {_describe(e)}", err=True, fg="red")
            raise typer.Exit(1) from None


app = typer.Typer(
    cls=OneLineErrors,
    name="kitti-lang",
    help="Replay and evaluate language-conditioned driving on KITTI, SemanticKITTI and built-in digital twins.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

_REGISTERED = False


def _print_version(value: bool) -> None:
    if value:
        from kitti_lang import __version__

        typer.echo(f"kitti-lang {__version__}")
        raise typer.Exit()


@app.callback()
def _options(
    version: bool = typer.Option(False, "--version", help="Print the version and exit.", is_eager=True,
                                 callback=_print_version),
) -> None:
    """Replay and evaluate language-conditioned driving on KITTI, SemanticKITTI and built-in digital twins."""


def _register() -> None:
    global _REGISTERED
    if _REGISTERED:
        return
    import importlib

    for name in ("data", "synth", "mapdb", "language", "waypoint", "replay", "view", "evaluate", "realism", "select"):  # pipeline order
        importlib.import_module(f"kitti_lang.cli.{name}").register(app)
    _REGISTERED = True


def main(argv: list[str] | None = None) -> None:
    """Run the app; every failure ends in one line on stderr and a non-zero exit code, never a traceback
    (set KITTI_LANG_DEBUG=1 to see the traceback of an unexpected error)."""
    import os

    from kitti_lang.errors import KittiLangError

    _register()
    try:
        app(args=argv, standalone_mode=True)
    except SystemExit as e:
        if e.code == 130:  # typer turns Ctrl-C into exit code 130 without a word
            typer.secho("interrupted", err=True)
        raise
    except KeyboardInterrupt:
        typer.secho("interrupted", err=True)
        sys.exit(130)
    except KittiLangError as e:
        typer.secho(f"error: {e}", err=True, fg="red")
        sys.exit(1)
    except Exception as e:  # noqa: BLE001 - the last line of defence against a traceback
        if os.environ.get("KITTI_LANG_DEBUG"):
            raise
        typer.secho(f"error: {_describe(e)}", err=True, fg="red")
        sys.exit(1)


def _describe(e: Exception) -> str:
    """One line for an exception that library code did not turn into a KittiLangError."""
    from pydantic import ValidationError

    if isinstance(e, ValidationError):
        err = e.errors()[0]
        where = ".".join(str(p) for p in err["loc"]) or e.title
        return f"{e.title}: {where}: {err['msg']}"
    if isinstance(e, UnicodeDecodeError):
        return f"a file is not UTF-8 text ({e.reason} at byte {e.start})"
    if isinstance(e, OSError):
        name = f"{e.filename}: " if e.filename else ""
        return f"{name}{e.strerror or e}"
    msg = str(e).strip().splitlines()[0] if str(e).strip() else ""
    return (f"unexpected {e.__class__.__name__}" + (f": {msg}" if msg else "")
            + " (a bug in kitti-lang; rerun with KITTI_LANG_DEBUG=1 for the traceback)")
