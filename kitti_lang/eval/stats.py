"""Small statistics for reports: success rates with Wilson 95 % confidence intervals."""

from __future__ import annotations

import math


def wilson_interval(successes: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """Wilson score interval for a binomial proportion (as fractions); (nan, nan) for n = 0."""
    if n == 0:
        return float("nan"), float("nan")
    p = successes / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


def pct_ci(successes: int, n: int) -> str:
    """'95.8 [92.1, 97.9]' in percent."""
    if n == 0:
        return "n/a"
    lo, hi = wilson_interval(successes, n)
    return f"{100 * successes / n:.1f} [{100 * lo:.1f}, {100 * hi:.1f}]"
