"""Realism profiles of the synthetic worlds: how much a twin or town looks like real KITTI.

- ``clean``: the generator as it was (synth-1): uniform streets, blanket verges, an ideal sensor. Its
  worlds, cache keys and the networks trained on them are unchanged.
- ``kitti``: KITTI-like. Streets follow a per-sequence street profile (``sequences.yaml`` ``streets``
  and ``kitti.NN.street``; towns use ``town_street``): carriageway and parking-lane widths, parked cars
  on both kerbs at a realistic density, sidewalks, paved forecourts and facades at short setbacks with
  driveways between them, street trees as separate crowns, fewer blanket verges; moving cars and people
  (SemanticKITTI's moving classes, which the map database drops). The sensor has the HDL-64E's laser
  elevations as measured on real KITTI 00 scans, the ego car's body as a blind spot, KITTI's reflectance
  (per class from its real quantiles, with its returns of reflectance 0; on cars by incidence angle), label noise at
  class boundaries and a share of unlabelled returns. Parked cars are shifted across their lane, each by its own draw.
- ``kitti-random``: ``kitti`` with the parameters in :data:`RANDOM_RANGES` drawn per world from a
  generator seeded by the world (town seed, or twin sequence and seed): for training that transfers.

The profile is chosen by ``--profile`` (``twin``, ``town``), else ``$KITTI_LANG_PROFILE``, else, for the
digital twins of 00-21, ``sequences.yaml`` ``twin_profile`` (``kitti``: reports/realism.md shows it closer to
the real scans of 00 than ``clean`` on most measures), else ``sequences.yaml`` ``synthetic_profile`` (``clean``:
the towns). It is recorded in ``synth.json`` and in
:class:`kitti_lang.sources.SourceInfo`, and (except for ``clean``) in the cache key of the world.
"""

from __future__ import annotations

import os

import numpy as np
from pydantic import BaseModel, ConfigDict, ValidationError

from kitti_lang.errors import ConfigError
from kitti_lang.synth.lidar import LidarSpec
from kitti_lang.synth.scenery import ScenerySettings, settings_record
from kitti_lang.synth.twin import TwinSettings

PROFILE_ENV = "KITTI_LANG_PROFILE"
PROFILES = ("clean", "kitti", "kitti-random")

# The HDL-64E of KITTI as its real scans of 00 show it (frames 0-100, every 5th scan with 64 complete rings:
# 16 scans): per ring, tan(elevation) of the returns against 1 / horizontal range is a line whose slope is the
# laser's height above the velodyne origin (upper block 0.21-0.26 m, median 0.236; lower 0.06-0.16 m, median
# 0.125) and whose intercept is its true elevation (below, top laser first; the lowest six, partly hidden by
# the car, from the lower block's linear fit: -9.52 - 0.496 deg per laser). The nominal table (2.0 .. -24.8 deg from the origin) is what
# these lasers look like from the origin at mid range.
KITTI_ELEVATIONS_DEG = (
    1.6, 1.32, 0.89, 0.59, 0.2, -0.07, -0.44, -0.79, -1.18, -1.48, -1.82, -2.18, -2.51, -2.83, -3.19, -3.5,
    -3.88, -4.19, -4.57, -4.89, -5.24, -5.6, -5.93, -6.3, -6.65, -6.97, -7.24, -7.66, -8.04, -8.27, -8.66, -9.25,
    -9.49, -9.98, -10.41, -10.89, -11.52, -12.04, -12.42, -12.87, -13.3, -13.93, -14.73, -15.19, -15.74, -16.15,
    -16.29, -17.21, -17.55, -17.94, -18.24, -19.04, -19.42, -19.93, -20.51, -20.83, -21.66, -22.15, -22.43, -22.92, -23.42,
    -23.92, -24.41, -24.91,
)
KITTI_LASER_Z_OFFSET = (0.236, 0.125)

# The sensor under the KITTI-like profiles (what the real scans of 00 show: 8.3 % of returns have
# reflectance 0, most of them on cars, poles and far asphalt; 1.7 % are unlabeled; no ground return nearer
# than ~4.5 m behind the car, ~3.9 m beside it)
KITTI_LIDAR = {
    "elevations_deg": KITTI_ELEVATIONS_DEG,
    "laser_z_offset": KITTI_LASER_Z_OFFSET,
    "body_blind": (-2.1, 1.9, 0.9, -0.73),
    "reflectance_model": "kitti",
    "label_jitter": 0.12,
    "unlabelled_share": 0.015,
    "range_noise": 0.025,
    "min_range": 1.2,
    # no mount_pitch: a twin cast with the sensor levelled on its ground and pitched 0.11 deg (fitted on real 00
    # frames 0-100, per-ring median ground range ahead) stores scans that disagree with its own poses/NN.txt by
    # the attitude difference (~1 %), so its map database misregisters: on drive00 (101 frames) occupancy
    # share L1 0.41 vs 0.24 with the pose's orientation, single-scan road IoU 0.418 vs 0.394 (frames 0-2)
    "dropout": 0.005,  # real 00: ~121k returns a scan (the clean sensor's 2 % dropout gives ~119k here)
}

# Scenery common to every street type under the KITTI-like profiles (a street profile overrides these)
KITTI_SCENERY = {
    "ground_fit": True,
    "mid_roughness": 0.01,
    "forecourt": 4.0,
    "moving_cars_per_100m": 0.8,
    "moving_pedestrians_per_100m": 0.4,
    "filler_share": 0.5,
    "hedge_segment": 4.0,
    # parked cars are not lined up: each sits up to 0.15 m either side of its parking lane's middle (a street profile
    # may move the range towards the kerb: cars parked with their kerb-side wheels on it)
    "parked_car_shift": (-0.15, 0.15),
}

# kitti-random: each parameter drawn uniformly from its range per world ("section.field": (low, high))
RANDOM_RANGES: dict[str, tuple[float, float]] = {
    "twin.lane_width": (3.0, 3.9),
    "twin.parking_share": (0.5, 1.0),
    "scenery.parking_occupancy": (0.5, 0.95),
    "scenery.tree_lined_share": (0.3, 0.9),
    "scenery.hedge_share": (0.3, 0.8),
    "scenery.no_gap_share": (0.4, 0.85),
    "scenery.forecourt": (1.0, 6.0),
    "scenery.moving_cars_per_100m": (0.0, 2.0),
    "scenery.moving_pedestrians_per_100m": (0.0, 1.0),
    "lidar.dropout": (0.0, 0.06),
    "lidar.range_noise": (0.01, 0.04),
    "lidar.label_jitter": (0.0, 0.25),
}
_TOWN_FIELDS = ("lane_width", "parking_share", "sidewalk")  # street-profile twin fields a town takes


class RealismProfile(BaseModel):
    """The resolved settings of one world under a profile, and what was drawn for it."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    street: str | None = None
    twin: TwinSettings = TwinSettings()
    scenery: ScenerySettings = ScenerySettings()
    lidar: LidarSpec = LidarSpec()
    drawn: dict[str, float] = {}

    @property
    def is_clean(self) -> bool:
        return self.name == "clean"

    def record(self) -> dict:
        """What synth.json and SourceInfo record (settings are recorded beside it)."""
        return {"name": self.name, "street": self.street, "drawn": dict(self.drawn)}

    def town_overrides(self) -> dict:
        """TownSettings fields a town takes from its street profile (lane width, parking share, sidewalks)."""
        d = self.twin.model_dump()
        return {k: d[k] for k in _TOWN_FIELDS} if not self.is_clean else {}


def resolve_profile_name(name: str | None = None, sequences=None, kind: str = "world") -> str:
    """``name`` > ``$KITTI_LANG_PROFILE`` > sequences.yaml ``twin_profile`` (``kind="twin"``: the digital twins of
    00-21, when it is set) > sequences.yaml ``synthetic_profile``; a ConfigError for others."""
    if name is None:
        name = os.environ.get(PROFILE_ENV) or None
        where = f"${PROFILE_ENV}"
    else:
        where = "--profile"
    if name is None:
        from kitti_lang.config import load_sequences

        seqs = sequences or load_sequences()
        name, where = seqs.synthetic_profile, "sequences.yaml synthetic_profile"
        if kind == "twin" and seqs.twin_profile is not None:
            name, where = seqs.twin_profile, "sequences.yaml twin_profile"
    if name not in PROFILES:
        raise ConfigError(f"{where}: unknown realism profile {name!r} (profiles: {', '.join(PROFILES)})")
    return name


def _build(model, base: dict, what: str):
    try:
        return model(**base)
    except ValidationError as e:
        err = e.errors()[0]
        where = ".".join(str(p) for p in err["loc"])
        raise ConfigError(f"realism profile: {what}.{where}: {err['msg']}") from None


def make_profile(name: str | None, street: str | None, world_seed: list[int], sequences=None,
                 kind: str = "world") -> RealismProfile:
    """The profile ``name`` for a world of street type ``street`` (a key of sequences.yaml ``streets``);
    ``world_seed`` seeds the draws of ``kitti-random``."""
    from kitti_lang.config import load_sequences

    name = resolve_profile_name(name, sequences, kind)
    if name == "clean":
        return RealismProfile(name="clean")
    seqs = sequences or load_sequences()
    sp = seqs.streets.get(street) if street else None
    if street and sp is None:
        raise ConfigError(f"sequences.yaml: street profile {street!r} is not in streets ({', '.join(seqs.streets) or 'none'})")
    sec = {"twin": dict(sp.twin) if sp else {}, "scenery": {**KITTI_SCENERY, **(sp.scenery if sp else {})},
           "lidar": dict(KITTI_LIDAR)}
    drawn: dict[str, float] = {}
    if name == "kitti-random":
        rng = np.random.default_rng([*world_seed, 4242])
        for key, (lo, hi) in RANDOM_RANGES.items():
            section, field = key.split(".")
            drawn[key] = round(float(rng.uniform(lo, hi)), 4)
            sec[section][field] = drawn[key]
    return RealismProfile(name=name, street=street, twin=_build(TwinSettings, sec["twin"], f"streets.{street}.twin"),
                          scenery=_build(ScenerySettings, sec["scenery"], f"streets.{street}.scenery"),
                          lidar=_build(LidarSpec, sec["lidar"], "lidar"), drawn=drawn)


def twin_profile(name: str | None, seq: str, seed: int = 0, sequences=None) -> RealismProfile:
    """The profile of KITTI ``seq``'s twin: its street type from sequences.yaml ``kitti.<seq>.street``."""
    from kitti_lang.config import load_sequences

    seqs = sequences or load_sequences()
    e = seqs.kitti.get(seq)
    return make_profile(name, e.street if e else None, [int(seq) if seq.isdigit() else 0, seed], seqs, kind="twin")


def town_profile(name: str | None, town_seed: int, sequences=None) -> RealismProfile:
    """The profile of a town (street type: sequences.yaml ``town_street``), draws seeded by its seed."""
    from kitti_lang.config import load_sequences

    seqs = sequences or load_sequences()
    return make_profile(name, seqs.town_street, [1000 + int(town_seed)], seqs)


def profile_key(p: RealismProfile) -> dict:
    """The part of a cache key a profile adds: nothing for ``clean`` (its keys predate profiles)."""
    if p.is_clean:
        return {}
    return {"profile": p.record()}


__all__ = ["KITTI_ELEVATIONS_DEG", "PROFILES", "PROFILE_ENV", "RANDOM_RANGES", "RealismProfile", "make_profile",
           "profile_key", "resolve_profile_name", "settings_record", "town_profile", "twin_profile"]
