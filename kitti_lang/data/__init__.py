"""KITTI odometry + SemanticKITTI data layer: readers, label taxonomy, pose sources, validation."""

from kitti_lang.data.kitti import KittiSequence, read_calib, read_labels, read_poses, read_scan, read_times
from kitti_lang.data.labels import BEV_CHANNELS, Taxonomy, default_taxonomy

__all__ = [
    "BEV_CHANNELS",
    "KittiSequence",
    "Taxonomy",
    "default_taxonomy",
    "read_calib",
    "read_labels",
    "read_poses",
    "read_scan",
    "read_times",
]
