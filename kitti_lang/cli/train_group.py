"""The shared ``kitti-lang train`` command group: each area registers its own training command on it.

    from kitti_lang.cli.train_group import get_train_app
    train_app = get_train_app(app)
    @train_app.command("nle") ...
"""

from __future__ import annotations

import typer

_TRAIN_APPS: dict[int, typer.Typer] = {}


def get_train_app(app: typer.Typer) -> typer.Typer:
    """The ``train`` sub-app of ``app``, created and added to ``app`` on the first call."""
    key = id(app)
    if key not in _TRAIN_APPS:
        train_app = typer.Typer(help="Train the models (NLE, WGN); each writes a checkpoint and its config.",
                                no_args_is_help=True)
        app.add_typer(train_app, name="train")
        _TRAIN_APPS[key] = train_app
    return _TRAIN_APPS[key]
