"""Settings: ``sequences.yaml`` (validated with pydantic), data-root resolution and the cache folder.

Every result kitti-lang writes records the resolved settings it was made with (see ``dump_settings``).
"""

from __future__ import annotations

import hashlib
import json
import os
from importlib import resources
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from kitti_lang.errors import ConfigError

SEQUENCES_ENV = "KITTI_LANG_SEQUENCES"
ROOT_ENV = "KITTI_ROOT"
CACHE_ENV = "KITTI_LANG_CACHE"


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class KittiEntry(Strict):
    frames: int = Field(gt=0)
    role: Literal["test", "finetune", "train", "validation", "available"]
    street: str | None = None  # a key of ``streets``: the twin's cross-section under a KITTI-like profile


class StreetProfile(Strict):
    """A street type's priors for the KITTI-like profiles (``sequences.yaml`` ``streets``): overrides of the
    twin's road-graph settings (``twin``: TwinSettings fields, e.g. lane_width, ego_offset, parking_share,
    sidewalk) and of the scenery (``scenery``: ScenerySettings fields). Validated when a world is built."""

    note: str = ""
    twin: dict[str, Any] = {}
    scenery: dict[str, Any] = {}


class TownEntry(Strict):
    """A named procedural town (added by the synthetic-worlds stage)."""

    seed: int
    size_m: float = Field(gt=50)
    role: Literal["train", "test", "validation", "available"] = "available"
    traffic_light_share: float = Field(default=0.5, ge=0, le=1)


class TownSeeds(Strict):
    """Roles of ``<town>-seedS`` towns by seed; a seed in no list is ``available``."""

    train: list[int] = []
    validation: list[int] = []
    test: list[int] = []

    def role(self, seed: int) -> str | None:
        for role in ("test", "validation", "train"):
            if seed in getattr(self, role):
                return role
        return None


class SequencesFile(Strict):
    data_root: str = "~/data/kitti"
    kitti: dict[str, KittiEntry]
    towns: dict[str, TownEntry] = {}
    town_seeds: TownSeeds = TownSeeds()
    streets: dict[str, StreetProfile] = {}
    town_street: str | None = None  # the street type of the procedural towns under a KITTI-like profile
    synthetic_profile: str = "clean"  # the realism profile of built-in worlds ($KITTI_LANG_PROFILE overrides it)
    twin_profile: str | None = None  # that of the digital twins of 00-21 (None: synthetic_profile; $KITTI_LANG_PROFILE overrides it)

    @field_validator("kitti")
    @classmethod
    def _two_digit_ids(cls, v):
        for k in v:
            if not (len(k) == 2 and k.isdigit()):
                raise ValueError(f"sequence id {k!r} must be two digits, like '00'")
        return v

    @model_validator(mode="after")
    def _known_streets(self):
        for k, e in self.kitti.items():
            if e.street is not None and e.street not in self.streets:
                raise ValueError(f"kitti.{k}.street: {e.street!r} is not in streets ({', '.join(self.streets) or 'none'})")
        if self.town_street is not None and self.town_street not in self.streets:
            raise ValueError(f"town_street: {self.town_street!r} is not in streets ({', '.join(self.streets) or 'none'})")
        return self


def town_entry(name: str, sequences: "SequencesFile | None" = None) -> "TownEntry | None":
    """A named town, or ``<town>-seed<S>``: that town's size and settings generated from seed S (an unseen
    town of the same kind). None when ``name`` is neither."""
    seqs = sequences or load_sequences()
    if name in seqs.towns:
        return seqs.towns[name]
    base, sep, seed = name.rpartition("-seed")
    if sep and base in seqs.towns and seed.isdigit():
        return seqs.towns[base].model_copy(update={"seed": int(seed)})
    return None


WORLD_PROFILE_SEP = "@"


def split_world(name: str) -> tuple[str, str | None]:
    """``'04@kitti'`` -> ``('04', 'kitti')``; ``'town1-seed13'`` -> ``('town1-seed13', None)``. A world name may
    carry the realism profile it is built under (the waypoint stage's ``--worlds``, ``--finetune``, training
    configs), so one command can train on KITTI-like towns and fine-tune on KITTI-like twins; without a suffix
    the world follows ``--profile`` / ``$KITTI_LANG_PROFILE``. The profile name is checked where the world is
    opened (:func:`kitti_lang.waypoint.dataset.parse_world`)."""
    base, sep, prof = str(name).partition(WORLD_PROFILE_SEP)
    if sep and not (base and prof):
        raise ConfigError(f"world {name!r}: expected NAME or NAME@PROFILE, e.g. 04@kitti")
    return base, (prof if sep else None)


def world_role(name: str, sequences: "SequencesFile | None" = None) -> str:
    """The protocol role of a world: a KITTI sequence id (its twin or the real sequence), a named town, or
    ``<town>-seedS``, with or without a realism profile (``04@kitti`` has the role of ``04``). Roles:
    ``train``, ``finetune``, ``validation``, ``test``, ``available``. A seed of a test town (town2's seed 2) is
    ``test`` for every base town, since it shares most of that town's grid."""
    seqs = sequences or load_sequences()
    name = split_world(name)[0]
    if name in seqs.kitti:
        return seqs.kitti[name].role
    if name in seqs.towns:
        return seqs.towns[name].role
    e = town_entry(name, seqs)
    if e is None:
        return "available"
    if any(t.seed == e.seed and t.role == "test" for t in seqs.towns.values()):
        return "test"
    return seqs.town_seeds.role(e.seed) or "available"


def refuse_test_worlds(names, what: str, purpose: str = "selection", sequences: "SequencesFile | None" = None,
                       also_validation: bool = False) -> None:
    """Raise a one-line ConfigError if any of ``names`` is a test world (role ``test`` in sequences.yaml):
    checkpoint selection and any tuning must use validation worlds only. With ``also_validation`` (training),
    validation worlds are refused as well, so that selecting on them stays meaningful."""
    seqs = sequences or load_sequences()
    for name in names:
        role = world_role(name, seqs)
        if role == "test":
            raise ConfigError(f"{what}: {name} is a test world (sequences.yaml role: test); {purpose} must not "
                              "read test worlds (validation worlds: " + ", ".join(validation_worlds(seqs)) + ")")
        if also_validation and role == "validation":
            raise ConfigError(f"{what}: {name} is a validation world (sequences.yaml role: validation); "
                              f"{purpose} must not read the worlds that checkpoints are selected on")


def validation_worlds(sequences: "SequencesFile | None" = None) -> list[str]:
    """The validation worlds: KITTI twins with role validation, then ``<town>-seedS`` for every base town and
    validation seed."""
    seqs = sequences or load_sequences()
    out = [k for k, e in seqs.kitti.items() if e.role == "validation"]
    out += [n for n, e in seqs.towns.items() if e.role == "validation"]
    base = [n for n, e in seqs.towns.items() if e.role in ("train", "test")]
    out += [f"{b}-seed{s}" for s in seqs.town_seeds.validation for b in base]
    return out


def sequences_path() -> Path:
    """The sequences.yaml in use: $KITTI_LANG_SEQUENCES, else the packaged copy.

    In a checkout the packaged ``kitti_lang/resources/sequences.yaml`` is a link to the top-level file (the
    source, copied into the sdist and wheel at build time), so editing that file takes effect; an installed
    program never looks beside its package (that folder is site-packages)."""
    env = os.environ.get(SEQUENCES_ENV)
    if env:
        return Path(env).expanduser()
    return Path(str(resources.files("kitti_lang") / "resources" / "sequences.yaml"))


def read_yaml(path: str | Path):
    """A YAML (or JSON) file's contents; unreadable or invalid files are a ConfigError naming the file."""
    path = Path(path)
    try:
        return yaml.safe_load(path.read_text())
    except OSError as e:
        raise ConfigError(f"{path}: cannot read ({e.strerror or e})") from None
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: not a UTF-8 text file (expected YAML or JSON)") from None
    except yaml.YAMLError as e:
        raise ConfigError(f"{path}: not valid YAML ({str(e).splitlines()[0]})") from None


def validate(model: type[BaseModel], raw, path: str | Path):
    """``model.model_validate(raw)``; the first problem becomes a one-line ConfigError 'FILE: key.path: message'."""
    try:
        return model.model_validate(raw)
    except ValidationError as e:
        err = e.errors()[0]
        where = ".".join(str(p) for p in err["loc"])
        msg = err["msg"].removeprefix("Value error, ")  # a validator's own sentence, not pydantic's label
        raise ConfigError(f"{path}: {where}: {msg}" if where else f"{path}: {msg}") from None


_SEQUENCES_CACHE: dict[tuple, SequencesFile] = {}


def load_sequences(path: str | Path | None = None) -> SequencesFile:
    """Load and validate sequences.yaml; any unknown key or bad value is a ConfigError naming the file.

    The validated file is kept per process while the file is unchanged (same resolved path, size, modification
    time and inode): parsing it costs ~50 ms, and a benchmark worker resolves the realism profile through it for
    every episode. A changed file is read again; an unreadable one fails as before."""
    path = Path(path) if path is not None else sequences_path()
    try:
        st = path.stat()
        key = (str(path.resolve()), st.st_size, st.st_mtime_ns, st.st_ino)
    except OSError:
        key = None  # read_yaml names the problem
    if key is not None and key in _SEQUENCES_CACHE:
        return _SEQUENCES_CACHE[key]
    raw = read_yaml(path)
    if not isinstance(raw, dict):
        raise ConfigError(f"{path}: expected a mapping at the top level")
    out = validate(SequencesFile, raw, path)
    if key is not None:
        _SEQUENCES_CACHE.clear()
        _SEQUENCES_CACHE[key] = out
    return out


def resolve_root(root: str | Path | None = None, sequences: SequencesFile | None = None) -> tuple[Path, str]:
    """The KITTI data root and where it came from: --root > $KITTI_ROOT > sequences.yaml data_root."""
    if root:
        return Path(root).expanduser().resolve(), "--root"
    env = os.environ.get(ROOT_ENV)
    if env:
        return Path(env).expanduser().resolve(), ROOT_ENV
    seqs = sequences or load_sequences()
    return Path(seqs.data_root).expanduser().resolve(), "sequences.yaml"


def cache_dir() -> Path:
    """Per-user cache: $KITTI_LANG_CACHE, else $XDG_CACHE_HOME/kitti-lang, else ~/.cache/kitti-lang.

    Created on first use; a path that is a file, cannot be created or is not writable is a ConfigError
    naming the variable it came from."""
    env = os.environ.get(CACHE_ENV)
    if env:
        base, what = Path(env).expanduser(), f"${CACHE_ENV}"
    else:
        xdg = os.environ.get("XDG_CACHE_HOME")
        base = Path(xdg or "~/.cache").expanduser() / "kitti-lang"
        what = "$XDG_CACHE_HOME/kitti-lang" if xdg else "the cache folder ~/.cache/kitti-lang"
    if base.is_dir() and os.access(base, os.W_OK | os.X_OK):
        return base
    from kitti_lang.safeio import check_output_dir

    return check_output_dir(base, what, create=True)


def bundled_kitti_dir() -> Path:
    """KITTI files shipped in the package: poses 00-10, calib/times/SemanticKITTI poses 00-21 (see NOTICE)."""
    return Path(str(resources.files("kitti_lang") / "resources" / "kitti"))


def stable_hash(obj, n: int = 16) -> str:
    """Short hex digest of a JSON-serialisable object (sorted keys), for cache keys."""
    blob = json.dumps(obj, sort_keys=True, default=str).encode()
    return hashlib.sha256(blob).hexdigest()[:n]


def dump_settings(obj) -> dict:
    """A JSON-ready dict of a pydantic model or dataclass, for writing next to results."""
    if isinstance(obj, BaseModel):
        return obj.model_dump(mode="json")
    if hasattr(obj, "__dataclass_fields__"):
        import dataclasses

        return json.loads(json.dumps(dataclasses.asdict(obj), default=str))
    return dict(obj)
