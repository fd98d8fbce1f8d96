"""kitti-lang: offline replay and evaluation of language-conditioned driving on KITTI.

Pipeline (one subpackage per stage, dependencies point down the list):
    data      KITTI odometry + SemanticKITTI readers, label taxonomy, pose sources
    synth     procedural towns, simulated HDL-64E, digital twins of KITTI 00-10
    mapdb     registered semantic point-cloud database, queried at virtual poses
    bev       projection to the paper's 9-channel bird's-eye view
    language  instruction corpus, NLE seq2seq model, rule-based reference parser
    waypoint  WGN CNN-D and the encoder-decoder baselines
    planning  OMPL RRT* adapter (the only module importing ompl)
    replay    the closed loop
    eval      sweeps, route benchmark, reports
    viz       rerun logging (the only module importing rerun)
    cli       the typer app (the only place that prints and exits)
"""

from importlib import metadata as _metadata

try:  # the one version is in pyproject.toml; the installed metadata carries it
    __version__ = _metadata.version("kitti-lang")
except _metadata.PackageNotFoundError:  # a source tree on sys.path that was never installed
    __version__ = "0+unknown"
