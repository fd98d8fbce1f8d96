"""How a result was made: the source revision and the package versions, recorded by every report,
checkpoint and replay summary."""

from __future__ import annotations

import importlib.metadata as md
import platform
import subprocess
from pathlib import Path

_PACKAGES = ("numpy", "torch", "open3d", "ompl", "rerun-sdk")
#: the tracked paths that decide a result (code, route annotations, sequence config); reports are outputs
_INPUTS = (":/kitti_lang", ":/annotations", ":/sequences.yaml", ":/pyproject.toml")


def _git(*args: str) -> str | None:
    try:
        out = subprocess.run(["git", *args], cwd=Path(__file__).resolve().parent, capture_output=True, text=True,
                             timeout=5)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() if out.returncode == 0 else None


def git_commit(short: bool = True) -> str | None:
    """The commit of the kitti-lang source tree, with ``+dirty`` when tracked code, annotations or config differ
    from it (the result then came from uncommitted changes). None outside a git checkout (an installed wheel)."""
    rev = _git("rev-parse", "--short", "HEAD") if short else _git("rev-parse", "HEAD")
    if not rev:
        return None
    status = _git("status", "--porcelain", "--untracked-files=no", "--", *_INPUTS)
    return rev + ("+dirty" if status else "")


def versions() -> dict[str, str]:
    """Python, kitti-lang and the heavy libraries that shape results."""
    out = {"python": platform.python_version(), "kitti-lang": md.version("kitti-lang")}
    for pkg in _PACKAGES:
        try:
            out[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            pass
    return out
