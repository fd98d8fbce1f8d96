"""Projection of a labelled ego-frame point cloud to the paper's 9-channel BEV, and the occupancy variant.

Semantic BEV (the input of WGN, paper Sec. III-B.1): 9 mutually exclusive binary masks in the order of
:data:`kitti_lang.data.labels.BEV_CHANNELS`. Each cell takes the channel of the points that fall in it
(after :class:`~kitti_lang.bev.spec.HeightRule`); when a cell holds points of several channels the
channel that comes first in ``Taxonomy.priority`` wins (default: pedestrian, vehicle, traffic light,
pole, building, vegetation, lane marking, road, unlabelled). A cell with no counted points is
**unlabelled**: the parts of the world the sensor never saw stay unlabelled, like the paper's partial
KITTI maps. Exactly one channel is set in every cell.

Two forms: :func:`project_labels` gives the (H, W) uint8 channel index image (fast, compact; what the
replay passes around), :func:`project` and :func:`one_hot` the (9, H, W) uint8 one-hot stack.

Occupancy variant (Baseline 1, the WGN trained "without semantics"): :func:`occupancy` gives two
mutually exclusive masks built from geometry alone, no labels:

- channel 0 ``free``: observed, and every counted point is ground-level (z at most
  ``spec.ground_z + spec.obstacle_height``, i.e. within 0.3 m of the road surface);
- channel 1 ``occupied``: some counted point (``z_min <= z <= z_max``) is higher than that.

Cells in neither channel were not observed.
"""

from __future__ import annotations

import numpy as np

from kitti_lang.bev.spec import BevSpec
from kitti_lang.data.labels import BEV_CHANNELS, Taxonomy, default_taxonomy
from kitti_lang.errors import KittiLangError

N_CHANNELS = len(BEV_CHANNELS)
OCCUPANCY_CHANNELS: tuple[str, ...] = ("free", "occupied")


def channel_scores(taxonomy: Taxonomy) -> tuple[np.ndarray, np.ndarray]:
    """``(score_of_channel (9,) uint8, channel_of_score (10,) uint8)``.

    ``score = 9 - priority rank`` (1..9, higher wins) and score 0 means "no point"; ``channel_of_score``
    turns a max-score image back into channel indices (score 0 -> unlabelled)."""
    rank = taxonomy.channel_rank.astype(np.int64)
    score = (N_CHANNELS - rank).astype(np.uint8)
    back = np.zeros(N_CHANNELS + 1, np.uint8)
    back[score] = np.arange(N_CHANNELS, dtype=np.uint8)
    return score, back


def scatter_max(flat: np.ndarray, values: np.ndarray, size: int) -> np.ndarray:
    """uint8 (size,): per cell the max of ``values`` over the points with that flat index (0 where none)."""
    img = np.zeros(size, np.uint8)
    if len(flat):
        np.maximum.at(img, flat, values)
    return img


def _check_points(points_ego, what: str) -> np.ndarray:
    P = np.asarray(points_ego)
    if P.ndim != 2 or P.shape[1] < 3:
        raise KittiLangError(f"{what}: expected ego-frame points with shape (N, 3), got shape {P.shape}")
    return P


def _flat_cells(P: np.ndarray, spec: BevSpec) -> tuple[np.ndarray, np.ndarray]:
    """(flat cell index of the points inside the grid, mask of those points)."""
    rc = spec.ego_xy_to_rowcol(P[:, :2])
    inside = spec.in_grid(rc)
    return rc[inside, 0] * spec.cols + rc[inside, 1], inside


def project_labels(points_ego: np.ndarray, channel_idx: np.ndarray, spec: BevSpec | None = None,
                   taxonomy: Taxonomy | None = None) -> np.ndarray:
    """(H, W) uint8 channel index image of labelled ego-frame points (N, 3) with BEV channels (N,)."""
    spec = spec or BevSpec()
    taxonomy = taxonomy or default_taxonomy()
    P = _check_points(points_ego, "project_labels")
    ch = np.asarray(channel_idx)
    if ch.shape != (len(P),):
        raise KittiLangError(f"project_labels: expected channel_idx with shape ({len(P)},), got shape {ch.shape}")
    if len(ch) and int(ch.max()) >= N_CHANNELS:
        raise KittiLangError(f"project_labels: channel index {int(ch.max())} out of range 0..{N_CHANNELS - 1} "
                             "(map class ids to channels with Taxonomy.class_to_channel_lut)")
    keep = spec.height.keep(P[:, 2], ch)
    P, ch = P[keep], ch[keep]
    flat, inside = _flat_cells(P, spec)
    score, back = channel_scores(taxonomy)
    img = scatter_max(flat, score[ch[inside]], spec.rows * spec.cols)
    return back[img].reshape(spec.shape)


def one_hot(label_img: np.ndarray, n_channels: int = N_CHANNELS) -> np.ndarray:
    """(C, H, W) uint8 one-hot masks of an (H, W) channel index image."""
    L = np.asarray(label_img)
    if L.ndim != 2:
        raise KittiLangError(f"one_hot: expected an (H, W) channel image, got shape {L.shape}")
    return (np.arange(n_channels, dtype=L.dtype)[:, None, None] == L[None]).astype(np.uint8)


def project(points_ego: np.ndarray, channel_idx: np.ndarray, spec: BevSpec | None = None,
            taxonomy: Taxonomy | None = None) -> np.ndarray:
    """(9, H, W) uint8 one-hot semantic BEV: exactly one channel set per cell."""
    return one_hot(project_labels(points_ego, channel_idx, spec, taxonomy))


def project_classes(points_ego: np.ndarray, class_id: np.ndarray, spec: BevSpec | None = None,
                    taxonomy: Taxonomy | None = None) -> np.ndarray:
    """:func:`project_labels` for SemanticKITTI class ids (N,) instead of channel indices."""
    taxonomy = taxonomy or default_taxonomy()
    return project_labels(points_ego, taxonomy.class_to_channel_lut[np.asarray(class_id)], spec, taxonomy)


def occupancy_scores(z: np.ndarray, spec: BevSpec) -> np.ndarray:
    """uint8 per point: 0 not counted, 1 ground-level, 2 obstacle (see module docstring)."""
    z = np.asarray(z)
    counted = (z >= spec.height.z_min) & (z <= spec.height.z_max)
    return np.where(counted, 1 + (z > spec.ground_z + spec.obstacle_height), 0).astype(np.uint8)


def occupancy_from_scores(score_img: np.ndarray) -> np.ndarray:
    """(2, H, W) uint8 [free, occupied] from an (H, W) max-score image of :func:`occupancy_scores`."""
    return np.stack([score_img == 1, score_img == 2]).astype(np.uint8)


def occupancy(points_ego: np.ndarray, spec: BevSpec | None = None) -> np.ndarray:
    """(2, H, W) uint8 occupancy BEV [free, occupied] from ego-frame points (N, 3); labels are not used."""
    spec = spec or BevSpec()
    P = _check_points(points_ego, "occupancy")
    s = occupancy_scores(P[:, 2], spec)
    flat, inside = _flat_cells(P, spec)
    img = scatter_max(flat, s[inside], spec.rows * spec.cols).reshape(spec.shape)
    return occupancy_from_scores(img)
