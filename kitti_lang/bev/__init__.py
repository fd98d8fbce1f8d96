"""The paper's 9-channel semantic BEV (and the occupancy variant): grid spec, projection, rendering.

Channel order: :data:`kitti_lang.data.labels.BEV_CHANNELS`; priority: ``Taxonomy.priority``.
Grid conventions: :mod:`kitti_lang.bev.spec` (row 0 ahead, column 0 left, ego fixed in the grid).
Rendering (matplotlib, imported lazily): :mod:`kitti_lang.bev.render`.
"""

from kitti_lang.bev.project import (
    OCCUPANCY_CHANNELS,
    channel_scores,
    occupancy,
    one_hot,
    project,
    project_classes,
    project_labels,
)
from kitti_lang.bev.spec import KITTI_LIDAR_HEIGHT, BevSpec, HeightRule

__all__ = ["KITTI_LIDAR_HEIGHT", "OCCUPANCY_CHANNELS", "BevSpec", "HeightRule", "channel_scores", "occupancy",
           "one_hot", "project", "project_classes", "project_labels"]
