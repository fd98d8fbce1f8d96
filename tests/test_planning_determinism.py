"""Same inputs and seed -> the same plan, whatever ran before in the process, and across processes."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import numpy as np

from kitti_lang.planning import PlannerSettings, plan
from tests.fixtures import planning_scenarios as S

from .conftest import REPO

CASES = [("T-right", 3), ("4way-left", 5), ("parked-car", 7)]
SETTINGS = PlannerSettings(try_direct=False)  # force RRT* so the sampler matters


def _digest(name: str, seed: int) -> list[float]:
    s = {sc.name: sc for sc in S.scenarios()}[name]
    r = plan(s.bev, s.goal_xy, settings=SETTINGS, seed=seed)
    return [r.iterations, round(r.length_m, 9), *np.round(r.path[-1], 9).tolist(), len(r.path)]


def test_same_seed_same_plan_in_process_regardless_of_history():
    first = [_digest(n, k) for n, k in CASES]
    _digest("curve", 11)  # unrelated planning in between
    _digest("T-left", 12)
    again = [_digest(n, k) for n, k in reversed(CASES)][::-1]
    assert first == again
    # and the seed matters: some other seed gives a different tree
    assert any(_digest(n, k + 100) != d for (n, k), d in zip(CASES, first))


def test_same_seed_same_plan_across_processes():
    here = [_digest(n, k) for n, k in CASES]
    code = textwrap.dedent(f"""
        import json, sys
        sys.path.insert(0, {str(REPO)!r})
        from tests.test_planning_determinism import _digest, CASES
        order = CASES if sys.argv[1] == "fwd" else list(reversed(CASES))
        out = {{f"{{n}}:{{k}}": _digest(n, k) for n, k in order}}
        print(json.dumps(out))
    """)
    for order in ("fwd", "rev"):
        proc = subprocess.run([sys.executable, "-c", code, order], capture_output=True, text=True, timeout=120,
                              cwd=REPO)
        assert proc.returncode == 0, proc.stderr
        got = json.loads(proc.stdout.strip().splitlines()[-1])
        assert [got[f"{n}:{k}"] for n, k in CASES] == here
        assert "Random number generation already started" not in proc.stderr
