"""BEV images: SemanticKITTI-like colours, a legend, and the ego marked (matplotlib, imported lazily).

The picture follows the grid convention: ahead is up, left is left; axes are in ego-frame metres. The ego
is a white triangle at (0, 0) pointing forward.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from kitti_lang.bev.project import OCCUPANCY_CHANNELS
from kitti_lang.bev.spec import BevSpec
from kitti_lang.data.labels import BEV_CHANNELS, CHANNEL_COLOURS
from kitti_lang.errors import KittiLangError

PALETTE = np.array([CHANNEL_COLOURS[c] for c in BEV_CHANNELS], np.uint8)  # (9, 3) RGB
OCCUPANCY_COLOURS = {"unobserved": (0, 0, 0), "free": (200, 200, 200), "occupied": (220, 60, 40)}


def label_rgb(label_img: np.ndarray) -> np.ndarray:
    """(H, W, 3) uint8 RGB of an (H, W) channel image (no matplotlib needed)."""
    L = np.asarray(label_img)
    if L.ndim != 2 or (L.size and int(L.max()) >= len(PALETTE)):
        raise KittiLangError(f"label_rgb: expected an (H, W) channel image with values 0..8, got shape {L.shape}")
    return PALETTE[L]


def occupancy_rgb(occ: np.ndarray) -> np.ndarray:
    """(H, W, 3) uint8 RGB of a (2, H, W) [free, occupied] occupancy BEV."""
    occ = np.asarray(occ)
    if occ.ndim != 3 or occ.shape[0] != len(OCCUPANCY_CHANNELS):
        raise KittiLangError(f"occupancy_rgb: expected a (2, H, W) occupancy BEV, got shape {occ.shape}")
    idx = np.where(occ[1] > 0, 2, np.where(occ[0] > 0, 1, 0))
    return np.array(list(OCCUPANCY_COLOURS.values()), np.uint8)[idx]


def _figure(rgb: np.ndarray, spec: BevSpec, legend: list[tuple[str, tuple[int, int, int]]], title: str | None):
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    fig, ax = plt.subplots(figsize=(7.2, 5.6), dpi=110)
    ax.imshow(rgb, extent=(spec.left_m, -spec.right_m, -spec.behind_m, spec.ahead_m), origin="upper",
              interpolation="nearest")
    ax.plot([0], [0], marker="^", markersize=11, color="white", markeredgecolor="black", markeredgewidth=1.2,
            linestyle="none")
    ax.set_xlabel("y (m, left +)")
    ax.set_ylabel("x (m, ahead +)")
    if title:
        ax.set_title(title, fontsize=9)
    handles = [Patch(facecolor=np.array(c) / 255.0, edgecolor="0.4", label=n) for n, c in legend]
    handles.append(plt.Line2D([], [], marker="^", color="white", markeredgecolor="black", linestyle="none",
                              markersize=9, label="ego (heading up)"))
    ax.legend(handles=handles, loc="center left", bbox_to_anchor=(1.02, 0.5), fontsize=8, frameon=False)
    fig.tight_layout()
    return fig, plt


def save_png(fig_plt, path: str | Path) -> Path:
    fig, plt = fig_plt
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        fig.savefig(path)
    except OSError as e:
        raise KittiLangError(f"{path}: cannot write PNG ({e.strerror or e})") from None
    finally:
        plt.close(fig)
    return path


def render_bev_png(label_img: np.ndarray, path: str | Path, spec: BevSpec | None = None,
                   title: str | None = None) -> Path:
    """Write a semantic BEV (an (H, W) channel image, or the (9, H, W) one-hot) as a PNG with legend and ego."""
    spec = spec or BevSpec()
    L = np.asarray(label_img)
    if L.ndim == 3:
        L = L.argmax(0)
    if L.shape != spec.shape:
        raise KittiLangError(f"render_bev_png: image shape {L.shape} does not match the BEV grid {spec.shape}")
    legend = [(n.replace("_", " "), CHANNEL_COLOURS[n]) for n in BEV_CHANNELS]
    return save_png(_figure(label_rgb(L), spec, legend, title), path)


def render_occupancy_png(occ: np.ndarray, path: str | Path, spec: BevSpec | None = None,
                         title: str | None = None) -> Path:
    """Write a (2, H, W) occupancy BEV as a PNG with legend and ego."""
    spec = spec or BevSpec()
    return save_png(_figure(occupancy_rgb(occ), spec, list(OCCUPANCY_COLOURS.items()), title), path)
