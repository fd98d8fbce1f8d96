"""SemanticKITTI label taxonomy and its mapping to the paper's 9 BEV channels.

Every SemanticKITTI class id is listed with its name and an RGB colour (the facts follow
SemanticKITTI's ``semantic-kitti.yaml``; the yaml stores BGR, this table stores RGB).

The paper (Talk to the Vehicle, IROS 2019) uses 9 mutually exclusive BEV channels:
``unlabelled, building, road, lane marking, vegetation, vehicle, traffic light, pole, pedestrian``.
SemanticKITTI has more classes than that, so some choices are needed:

- ``parking`` is drivable tarmac and maps to **road**; ``lane-marking`` has its own channel.
- ``sidewalk`` and ``other-ground`` are not drivable and not one of the paper's classes: they map to
  **unlabelled** (the paper's CARLA maps also fold sidewalks into the background). The planner treats
  everything except road and lane marking as non-drivable, so sidewalks are still avoided.
- ``fence`` and ``other-structure`` map to **building** (static, vertical, non-drivable structure).
- ``trunk`` and ``terrain`` map to **vegetation**.
- SemanticKITTI has no traffic-light class: signal heads are annotated as ``traffic-sign``, so
  ``traffic-sign`` maps to **traffic light**. The synthetic worlds label their signal heads 81 and place
  no other signs, so the channel means "traffic signal" there; on real KITTI it also holds plain signs.
- ``person``, ``bicyclist``, ``motorcyclist`` map to **pedestrian**; every vehicle class to **vehicle**.
- Moving classes (252-259) map like their static twins, but the map database drops them
  (``MOVING_CLASSES``): a registered map must not smear moving objects along their tracks.
- ``outlier`` and ``other-object`` map to **unlabelled**.

The mapping is configurable: ``Taxonomy.from_yaml(path)`` reads ``{channel_of: {class_id: channel_name}}``
overrides, and ``priority`` decides which channel a BEV cell gets when it holds several classes.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from kitti_lang.errors import ConfigError

BEV_CHANNELS: tuple[str, ...] = (
    "unlabelled",
    "building",
    "road",
    "lane_marking",
    "vegetation",
    "vehicle",
    "traffic_light",
    "pole",
    "pedestrian",
)
CHANNEL_INDEX = {name: i for i, name in enumerate(BEV_CHANNELS)}

# id: (name, RGB colour)
SEMANTIC_KITTI_CLASSES: dict[int, tuple[str, tuple[int, int, int]]] = {
    0: ("unlabeled", (0, 0, 0)),
    1: ("outlier", (255, 0, 0)),
    10: ("car", (100, 150, 245)),
    11: ("bicycle", (100, 230, 245)),
    13: ("bus", (100, 80, 250)),
    15: ("motorcycle", (30, 60, 150)),
    16: ("on-rails", (0, 0, 255)),
    18: ("truck", (80, 30, 180)),
    20: ("other-vehicle", (0, 0, 255)),
    30: ("person", (255, 30, 30)),
    31: ("bicyclist", (255, 40, 200)),
    32: ("motorcyclist", (150, 30, 90)),
    40: ("road", (255, 0, 255)),
    44: ("parking", (255, 150, 255)),
    48: ("sidewalk", (75, 0, 75)),
    49: ("other-ground", (175, 0, 75)),
    50: ("building", (255, 200, 0)),
    51: ("fence", (255, 120, 50)),
    52: ("other-structure", (255, 150, 0)),
    60: ("lane-marking", (150, 255, 170)),
    70: ("vegetation", (0, 175, 0)),
    71: ("trunk", (135, 60, 0)),
    72: ("terrain", (150, 240, 80)),
    80: ("pole", (255, 240, 150)),
    81: ("traffic-sign", (255, 0, 0)),
    99: ("other-object", (50, 255, 255)),
    252: ("moving-car", (100, 150, 245)),
    253: ("moving-bicyclist", (255, 40, 200)),
    254: ("moving-person", (255, 30, 30)),
    255: ("moving-motorcyclist", (150, 30, 90)),
    256: ("moving-on-rails", (0, 0, 255)),
    257: ("moving-bus", (100, 80, 250)),
    258: ("moving-truck", (80, 30, 180)),
    259: ("moving-other-vehicle", (0, 0, 255)),
}
CLASS_ID = {name: cid for cid, (name, _) in SEMANTIC_KITTI_CLASSES.items()}
MOVING_CLASSES: frozenset[int] = frozenset(range(252, 260))

DEFAULT_CHANNEL_OF: dict[int, str] = {
    0: "unlabelled", 1: "unlabelled", 99: "unlabelled", 48: "unlabelled", 49: "unlabelled",
    10: "vehicle", 11: "vehicle", 13: "vehicle", 15: "vehicle", 16: "vehicle", 18: "vehicle", 20: "vehicle",
    252: "vehicle", 256: "vehicle", 257: "vehicle", 258: "vehicle", 259: "vehicle",
    30: "pedestrian", 31: "pedestrian", 32: "pedestrian", 253: "pedestrian", 254: "pedestrian", 255: "pedestrian",
    40: "road", 44: "road",
    60: "lane_marking",
    50: "building", 51: "building", 52: "building",
    70: "vegetation", 71: "vegetation", 72: "vegetation",
    80: "pole",
    81: "traffic_light",
}

# When a BEV cell holds points of several channels, the first in this list wins. Small, safety-relevant
# objects first (they cover few cells), then structure, then the ground classes; lane marking beats road
# because markings are painted on the road.
DEFAULT_PRIORITY: tuple[str, ...] = (
    "pedestrian", "vehicle", "traffic_light", "pole", "building", "vegetation", "lane_marking", "road",
    "unlabelled",
)

# BEV display colours (RGB), SemanticKITTI-like.
CHANNEL_COLOURS: dict[str, tuple[int, int, int]] = {
    "unlabelled": (0, 0, 0),
    "building": (255, 200, 0),
    "road": (255, 0, 255),
    "lane_marking": (150, 255, 170),
    "vegetation": (0, 175, 0),
    "vehicle": (100, 150, 245),
    "traffic_light": (255, 0, 0),
    "pole": (255, 240, 150),
    "pedestrian": (255, 30, 30),
}


@dataclass(frozen=True)
class Taxonomy:
    """Class ids -> BEV channels, with the cell priority rule."""

    channel_of: dict[int, str] = field(default_factory=lambda: dict(DEFAULT_CHANNEL_OF))
    priority: tuple[str, ...] = DEFAULT_PRIORITY

    def __post_init__(self):
        for cid, ch in self.channel_of.items():
            if ch not in CHANNEL_INDEX:
                raise ConfigError(f"class {cid} maps to unknown BEV channel {ch!r}; channels are {', '.join(BEV_CHANNELS)}")
        if sorted(self.priority) != sorted(BEV_CHANNELS):
            raise ConfigError(f"priority must list each BEV channel once, got {list(self.priority)}")

    @property
    def class_to_channel_lut(self) -> np.ndarray:
        """uint8 LUT of size 65536: semantic class id -> channel index (unknown ids -> unlabelled)."""
        lut = np.zeros(1 << 16, np.uint8)
        for cid, ch in self.channel_of.items():
            lut[cid] = CHANNEL_INDEX[ch]
        return lut

    @property
    def channel_rank(self) -> np.ndarray:
        """rank[channel] = position in the priority list (0 wins)."""
        rank = np.zeros(len(BEV_CHANNELS), np.uint8)
        for r, ch in enumerate(self.priority):
            rank[CHANNEL_INDEX[ch]] = r
        return rank

    @classmethod
    def from_yaml(cls, path: str | Path) -> "Taxonomy":
        """Load overrides: ``channel_of: {id: channel}`` (merged over the defaults) and ``priority: [...]``."""
        path = Path(path)
        try:
            raw = yaml.safe_load(path.read_text()) or {}
        except (OSError, yaml.YAMLError) as e:
            raise ConfigError(f"{path}: cannot read taxonomy yaml ({e.__class__.__name__}: {e})") from None
        unknown = set(raw) - {"channel_of", "priority"}
        if unknown:
            raise ConfigError(f"{path}: unknown key(s) {sorted(unknown)}; expected channel_of, priority")
        channel_of = dict(DEFAULT_CHANNEL_OF)
        for k, v in (raw.get("channel_of") or {}).items():
            channel_of[int(k)] = str(v)
        return cls(channel_of=channel_of, priority=tuple(raw.get("priority", DEFAULT_PRIORITY)))


def default_taxonomy() -> Taxonomy:
    return Taxonomy()


def class_name(cid: int) -> str:
    return SEMANTIC_KITTI_CLASSES.get(int(cid), (f"unknown-{cid}", None))[0]


def split_label(raw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """SemanticKITTI uint32 label -> (semantic class uint16: low 16 bits, instance uint16: high 16 bits)."""
    raw = np.asarray(raw, dtype=np.uint32)
    return (raw & 0xFFFF).astype(np.uint16), (raw >> 16).astype(np.uint16)
