"""The visualisation package's error type."""

from kitti_lang.errors import KittiLangError


class VizError(KittiLangError):
    """A recording could not be written or does not verify; the message carries the rerun output."""
