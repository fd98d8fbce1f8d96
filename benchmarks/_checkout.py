"""Benchmarks run from a checkout: this puts its root on ``sys.path`` so that they can use the hand-made worlds
of ``tests/fixtures`` (which are not installed with kitti-lang). Import it before ``tests.fixtures``."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))
