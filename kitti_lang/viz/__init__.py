"""Visualisation of replays: the only package in kitti-lang that imports ``rerun`` (lazily, in
``recording.py``; ``viewer.py`` runs the rerun CLI).

- :class:`ReplayLogger` (protocol the replay loop logs to), :class:`NullLogger` (logs nothing),
  :class:`RerunLogger` (writes an ``.rrd`` recording), :func:`verify_recording` (``rerun rrd verify``).
- :func:`find_recording` (the ``.rrd`` of a run folder), :class:`WebViewer` (serves a recording to a browser).
"""

from kitti_lang.viz.errors import VizError
from kitti_lang.viz.logger import NullLogger, ReplayLogger
from kitti_lang.viz.recording import BEV_CLASS_OFFSET, RerunLogger, annotation_classes, verify_recording
from kitti_lang.viz.viewer import WebViewer, find_recording

__all__ = ["BEV_CLASS_OFFSET", "NullLogger", "ReplayLogger", "RerunLogger", "VizError", "WebViewer",
           "annotation_classes", "find_recording", "verify_recording"]
