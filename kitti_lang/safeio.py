"""Output paths checked before work starts, and results written atomically (temp file + rename).

Every command that writes somewhere calls :func:`check_output_dir` / :func:`check_output_file` on its
``--out``-like options *before* any work, so a bad path costs nothing; results are then written with
:func:`atomic_write_text` (or inside :func:`atomic_path`) so that a failure or Ctrl-C never leaves a
half-written file or a stray ``*.tmp`` behind.
"""

from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from pathlib import Path

from kitti_lang.errors import ConfigError


def _why(e: OSError) -> str:
    return e.strerror or e.__class__.__name__


def check_output_dir(path: str | Path, option: str, create: bool = False) -> Path:
    """``path`` as an output folder: refused (ConfigError naming ``option``) if it is a file, cannot be
    created or is not writable. Created (with parents) when ``create``; otherwise nothing is made (a refused
    command leaves no empty folder behind)."""
    p = Path(path).expanduser()
    if p.exists() and not p.is_dir():
        raise ConfigError(f"{option} {p}: exists and is not a folder")
    if not p.exists():
        # the nearest existing ancestor must be a folder we can write into
        anc = p
        while not anc.exists() and anc != anc.parent:
            anc = anc.parent
        if not anc.is_dir():
            raise ConfigError(f"{option} {p}: cannot create the folder ({anc} is a file)")
        if not create:
            _probe(anc, option, p)
            return p
        try:
            p.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise ConfigError(f"{option} {p}: cannot create the folder ({_why(e)})") from None
    _probe(p, option, p)
    return p


def _probe(folder: Path, option: str, shown: Path) -> None:
    try:
        fd, name = tempfile.mkstemp(prefix=".kitti-lang-write-test-", dir=folder)
    except OSError as e:
        raise ConfigError(f"{option} {shown}: folder is not writable ({_why(e)})") from None
    os.close(fd)
    os.unlink(name)


def check_output_file(path: str | Path, option: str, suffixes: tuple[str, ...] | None = None) -> Path:
    """``path`` as an output file: refused if it is a folder, has the wrong suffix, or its folder cannot be
    created or written (nothing is created here)."""
    p = Path(path).expanduser()
    if str(path).endswith(os.sep) or p.is_dir():
        raise ConfigError(f"{option} {p}: is a folder; give a file name" +
                          (f" ending in {' or '.join(suffixes)}" if suffixes else ""))
    if suffixes and p.suffix.lower() not in suffixes:
        raise ConfigError(f"{option} {p}: expected a file name ending in {' or '.join(suffixes)}, "
                          f"got {p.suffix or 'no suffix'!r}")
    check_output_dir(p.parent if str(p.parent) else Path("."), option)
    if p.exists() and not os.access(p, os.W_OK):
        raise ConfigError(f"{option} {p}: file exists and is not writable")
    return p


@contextmanager
def atomic_path(path: str | Path):
    """Yields a temporary path beside ``path`` (``.<stem>.tmp-<random><suffix>``: writers that go by the suffix,
    like matplotlib, still see it); on success it replaces ``path``, on failure it is removed."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.tmp-", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~_umask())  # the permissions a plain open() would give
    try:
        yield Path(tmp)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def _umask() -> int:
    m = os.umask(0)
    os.umask(m)
    return m


def atomic_write_text(path: str | Path, text: str) -> Path:
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_text(text)
    return path


def atomic_write_bytes(path: str | Path, data: bytes) -> Path:
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)
    return path
