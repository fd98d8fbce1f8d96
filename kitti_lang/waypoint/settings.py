"""Pydantic settings of the waypoint stage: labels, dataset, model, training. One root, ``WgnSettings``,
is dumped as ``config.json`` next to every checkpoint and every evaluation.

The three presets (``MODEL_PRESETS``) are the paper's three networks:

- ``cnn-d``   WGN CNN-Dense: 9-channel BEV + token -> Gaussian (mu, sigma) waypoint, plus the scene head.
- ``ed``      Baseline 2: encoder-decoder, 9-channel BEV -> 2-channel goal map; the token picks a goal.
- ``ed-nosem`` Baseline 1: the same encoder-decoder on the occupancy-only BEV.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from kitti_lang.truth.labels import LabelSettings

ModelName = Literal["cnn-d", "ed", "ed-nosem"]
MODEL_NAMES: tuple[str, ...] = ("cnn-d", "ed", "ed-nosem")


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class SamplingSettings(Strict):
    """Where poses are drawn on a world's lanes, and how they are perturbed."""

    poses: int = Field(8000, gt=0, description="base poses per world (the paper: 4000 in CARLA Town1)")
    junction_share: float = Field(0.6, ge=0, le=1, description="share of poses drawn within junction_zone_m before a junction")
    junction_zone_m: float = Field(28.0, gt=0)
    max_yaw_deg: float = Field(75.0, ge=0, description="yaw perturbation drawn uniformly in +-this")
    max_lateral_m: float = Field(1.5, ge=0, description="lateral offset from the lane centre drawn in +-this")
    min_before_junction_m: float = Field(1.0, ge=0, description="no poses closer than this before a junction centre")
    skew_share: float = Field(0.0, ge=0, le=1, description="share of the junction_share poses drawn on lanes that "
                              "approach a skewed junction (an arm more than skew_min_deg off its chord, see "
                              "dataset.junction_skew_deg); 0 = plain length-weighted sampling")
    skew_min_deg: float = Field(15.0, ge=0, le=90, description="arm skew that makes a junction skewed (skew_share)")


class DatasetSettings(Strict):
    worlds: tuple[str, ...] = ("town1",)
    sampling: SamplingSettings = SamplingSettings()
    labels: LabelSettings = LabelSettings()
    seed: int = 0


class ModelSettings(Strict):
    """Architecture. ``architecture='cnn-d'``: residual CNN -> feature, concat token embedding -> dense
    layers -> (mu, sigma). ``'ed'``: residual encoder -> decoder -> 2-channel goal map. Both carry the scene
    head on the encoder feature (junction ahead, its distance, left/straight/right available, light)."""

    name: ModelName = "cnn-d"
    architecture: Literal["cnn-d", "ed"] = "cnn-d"
    input: Literal["semantic", "occupancy"] = "semantic"
    downsample: int = Field(2, ge=1, description="average-pool the one-hot input by this first")
    stem_stride: int = Field(2, ge=1, description="stride of the 5x5 stem conv (after the pooling)")
    channels: tuple[int, ...] = (24, 32, 48, 64)
    strides: tuple[int, ...] | None = Field(None, description="stride of each residual stage (None: 2 each)")
    coords: bool = Field(False, description="append normalised row/column channels to the input (CoordConv)")
    dropout: float = Field(0.0, ge=0, lt=1, description="dropout after each dense layer (CNN-D)")
    feature_dim: int = Field(256, gt=0)
    token_dim: int = Field(32, gt=0)
    dense_width: int = Field(256, gt=0, description="the paper uses 1024")
    dense_layers: int = Field(3, ge=1, description="the paper uses 3")
    isotropic_sigma: bool = Field(False, description="eq. 2 with one sigma for x and y (the paper) or one per axis")
    goal_weight: float = Field(20.0, gt=0, description="ED: alpha of the goal class in eq. 1 (background 1)")
    goal_radius_m: float = Field(1.5, gt=0, description="ED: goal discs of this radius in the target map")
    waypoint_scale_m: float = Field(10.0, gt=0, description="mu is predicted in units of this")


class TrainSettings(Strict):
    epochs: int = Field(14, gt=0)
    batch_size: int = Field(32, gt=0)
    lr: float = Field(2e-3, gt=0)
    weight_decay: float = Field(1e-4, ge=0)
    aux_weight: float = Field(1.0, ge=0, description="weight of the scene-head loss")
    mse_weight: float = Field(0.1, ge=0, description="CNN-D: small squared-error term beside the NLL (stabilises early epochs)")
    val_fraction: float = Field(0.1, ge=0, lt=1)
    augment: bool = Field(False, description="random cell dropout and occlusion of training BEVs (partial maps)")
    drop_max: float = Field(0.3, ge=0, le=1, description="augment: cells set to unlabelled with p ~ U(0, drop_max) x range")
    occlude_p: float = Field(0.3, ge=0, le=1, description="augment: chance of one occluded rectangle per BEV")
    threads: int = Field(1, ge=1, le=2, description="torch threads; 1 by default: on the shared 2-core machine two "
                         "threads ran 12x slower per batch than one (oversubscription)")
    seed: int = 0


class FinetuneSettings(Strict):
    worlds: tuple[str, ...] = ()
    epochs: int = Field(4, gt=0)
    lr: float = Field(5e-4, gt=0)
    poses: int = Field(1500, gt=0, description="base poses per fine-tuning world")
    mix_base_share: float = Field(0.5, ge=0, le=1, description="share of each fine-tune batch drawn from the base data")


class WgnSettings(Strict):
    model: ModelSettings = ModelSettings()
    data: DatasetSettings = DatasetSettings()
    train: TrainSettings = TrainSettings()
    finetune: FinetuneSettings | None = None


MODEL_PRESETS: dict[str, ModelSettings] = {
    "cnn-d": ModelSettings(name="cnn-d", architecture="cnn-d", input="semantic", strides=(2, 2, 1), coords=True,
                           dropout=0.1),
    "ed": ModelSettings(name="ed", architecture="ed", input="semantic", coords=True),
    "ed-nosem": ModelSettings(name="ed-nosem", architecture="ed", input="occupancy", coords=True),
}
TRAIN_PRESET = TrainSettings(augment=True, epochs=16)


def preset(name: str) -> WgnSettings:
    """The default settings of one of the three networks."""
    from kitti_lang.errors import ConfigError

    if name not in MODEL_PRESETS:
        raise ConfigError(f"--model {name!r}: expected one of {', '.join(MODEL_NAMES)}")
    return WgnSettings(model=MODEL_PRESETS[name], train=TRAIN_PRESET)
