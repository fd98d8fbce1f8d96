"""Report pages with rows for several realism profiles (``--profiles clean,kitti`` on ``sweep``, ``benchmark``,
``replay-report``): the same evaluation run once per profile, its worlds built under that profile (the commands
open worlds implicitly, so the profile is set as ``$KITTI_LANG_PROFILE`` for the run and the worker processes it
spawns), and the rows of each profile side by side, named.

World names of a non-clean profile carry it (``00@kitti``, as in the waypoint stage), so page headers and
captions (:mod:`kitti_lang.eval.protocol`) list both the clean and the KITTI-like worlds with their roles.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from contextlib import contextmanager


def parse_profiles(spec: str | None, kind: str = "world") -> list[str]:
    """``--profiles``: comma-separated realism profiles (default: the active one only: ``$KITTI_LANG_PROFILE``,
    else sequences.yaml, whose ``twin_profile`` applies to ``kind="twin"``, the commands that drive the digital
    twins only); a one-line ConfigError for an unknown or repeated one."""
    from kitti_lang.errors import ConfigError
    from kitti_lang.synth.profiles import PROFILES, resolve_profile_name

    if spec is None or not spec.strip():
        return [resolve_profile_name(kind=kind)]
    names = [p.strip() for p in spec.split(",") if p.strip()]
    for p in names:
        if p not in PROFILES:
            raise ConfigError(f"--profiles {spec!r}: unknown realism profile {p!r} (profiles: {', '.join(PROFILES)})")
    if len(set(names)) != len(names):
        raise ConfigError(f"--profiles {spec!r}: a profile given more than once")
    return names


@contextmanager
def under_profile(profile: str) -> Iterator[None]:
    """Worlds opened inside (and in worker processes started inside) are built under ``profile``."""
    from kitti_lang.synth.profiles import PROFILE_ENV

    old = os.environ.get(PROFILE_ENV)
    os.environ[PROFILE_ENV] = profile
    try:
        yield
    finally:
        if old is None:
            os.environ.pop(PROFILE_ENV, None)
        else:
            os.environ[PROFILE_ENV] = old


def profiled_name(name: str, profile: str | None) -> str:
    """``'00'`` under ``kitti`` -> ``'00@kitti'``; clean worlds keep their names."""
    return name if profile in (None, "clean") else f"{name}@{profile}"


def row_label(label: str, profile: str | None, profiles: list[str]) -> str:
    """A table row's label, with the profile named when the page has rows of several."""
    return f"{label} — {profile}" if len(profiles) > 1 and profile else label
