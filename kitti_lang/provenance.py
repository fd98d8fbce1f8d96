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


def source_checkout() -> Path | None:
    """The kitti-lang git checkout this package was imported from, or None for an installed package.

    A checkout is the folder above ``kitti_lang/`` holding both ``pyproject.toml`` and ``.git`` (a folder, or a
    file in a worktree). Asking git from the package folder alone would be wrong for an installed package:
    a virtual environment or a ``pip install --target`` folder inside some other repository would report
    that repository's commit."""
    top = Path(__file__).resolve().parent.parent
    if (top / ".git").exists() and (top / "pyproject.toml").is_file():
        return top
    return None


def _git(*args: str) -> str | None:
    top = source_checkout()
    if top is None:
        return None
    try:
        out = subprocess.run(["git", *args], cwd=top, capture_output=True, text=True, timeout=5)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() if out.returncode == 0 else None


def git_commit(short: bool = True) -> str | None:
    """The commit of the kitti-lang source tree, with ``+dirty`` when tracked code, annotations or config differ
    from it (the result then came from uncommitted changes). None outside a kitti-lang checkout (an installed
    package: its version, in :func:`versions`, says what it is)."""
    rev = _git("rev-parse", "--short", "HEAD") if short else _git("rev-parse", "HEAD")
    if not rev:
        return None
    status = _git("status", "--porcelain", "--untracked-files=no", "--", *_INPUTS)
    return rev + ("+dirty" if status else "")


def versions() -> dict[str, str]:
    """Python, kitti-lang and the heavy libraries that shape results."""
    from kitti_lang import __version__

    out = {"python": platform.python_version(), "kitti-lang": __version__}
    for pkg in _PACKAGES:
        try:
            out[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            pass
    return out


def repo_root() -> Path:
    """The checkout (or install) root holding the kitti_lang package."""
    return Path(__file__).resolve().parents[1]


def portable_path(p) -> str:
    """A path as provenance records it, never naming a machine's /tmp or home: under the cache folder
    ``cache_dir()/REL``, under the checkout ``REL`` (relative to its root), anything else ``<outside>/NAME``."""
    if p is None:
        return None
    s = str(p)
    try:
        path = Path(s).expanduser()
        if not path.is_absolute():
            return s
        path = path.resolve()
        from kitti_lang.config import cache_dir

        for base, fmt in ((cache_dir().resolve(), "cache_dir()/{}"), (repo_root(), "{}")):
            try:
                return fmt.format(path.relative_to(base).as_posix())
            except ValueError:
                continue
    except OSError:
        pass
    return f"<outside>/{Path(s).name}"


def portable_command(command: str) -> str:
    """``command`` with every absolute path argument made :func:`portable_path` (``--opt=/abs`` too)."""
    import shlex

    try:
        parts = shlex.split(command)
    except ValueError:
        return command
    out = []
    for a in parts:
        if "=" in a and a.startswith("--"):
            k, v = a.split("=", 1)
            out.append(f"{k}={portable_path(v)}" if v.startswith(("/", "~")) else a)
        else:
            out.append(portable_path(a) if a.startswith(("/", "~")) else a)
    return " ".join(shlex.quote(a) for a in out)
