"""Route generation in procedural towns for the Tables IV/V benchmark (the paper's LCSD: 40 routes with
one turn, 20 with two, 10 with three, per town).

A route is a random drive on the town's road graph (right-hand traffic, lane centre), turning left or
right at junctions with 0-2 junctions passed straight between turns, then split into tokens, waypoints
and a natural-language instruction exactly as the KITTI annotations are
(:func:`kitti_lang.replay.annotations.generate_routes`). Seeded and deterministic.
"""

from __future__ import annotations

import math
import random

import numpy as np

from kitti_lang.replay.annotations import Route, generate_routes

PAPER_COUNTS = {1: 40, 2: 20, 3: 10}


def _walk(graph, r: random.Random, turns: int, max_straight: int = 2) -> list[int] | None:
    """A node path with exactly ``turns`` turns at junctions, ending one road past the last turn."""
    roads = [rd for rd in graph.roads.values() if rd.length > 40]
    if not roads:
        return None
    rd = r.choice(roads)
    a, b = (rd.u, rd.v) if r.random() < 0.5 else (rd.v, rd.u)
    path = [a, b]
    done = 0
    straight_left = r.randint(0, max_straight)
    seen = {a, b}
    while True:
        node = path[-1]
        prev = path[-2]
        arrive = graph.edge_between(prev, node)
        P = arrive.oriented(prev)
        heading = math.atan2(*(P[-1] - P[-2])[::-1])
        if not graph.nodes[node].is_junction:
            nxt = [m for m, _ in graph.neighbours(node) if m != prev]
            if not nxt:
                return None  # dead end
            path.append(nxt[0])
            if nxt[0] in seen:
                return None
            seen.add(nxt[0])
            continue
        br = graph.classify_branches(node, heading, arrived_by=arrive.id)
        turn_opts = [k for k in ("left", "right") if k in br]
        if straight_left > 0 and "straight" in br:
            choice = "straight"
            straight_left -= 1
        elif turn_opts:
            choice = r.choice(turn_opts)
            done += 1
            straight_left = r.randint(0, max_straight)
        elif "straight" in br:
            choice = "straight"
        else:
            return None
        nxt = br[choice].other
        if nxt in seen:
            return None
        seen.add(nxt)
        path.append(nxt)
        if done == turns and choice != "straight":
            return path  # the road after the last turn holds the destination


def town_routes(town: str, graph, seed: int = 0, counts: dict[int, int] | None = None,
                max_tries: int = 20000) -> list[tuple[Route, np.ndarray]]:
    """``counts[t]`` routes with ``t`` turns; each returned with its drive polyline (M, 2), whose sample
    indices play the role of frames in the route's waypoints."""
    counts = counts or PAPER_COUNTS
    r = random.Random(seed)
    out: list[tuple[Route, np.ndarray]] = []
    seen_paths = set()
    for t, n in sorted(counts.items()):
        got = 0
        for _ in range(max_tries):
            if got == n:
                break
            path = _walk(graph, r, t)
            if not path or len(path) < 3 or tuple(path) in seen_paths:
                continue
            xy = graph.route_polyline(path, step=1.0)
            routes = generate_routes(town, xy, graph, seed=r.randrange(1 << 30), turns=t, lead_m=30.0, tail_m=25.0)
            if len(routes) != 1 or routes[0].turns != t:
                continue
            seen_paths.add(tuple(path))
            got += 1
            rt = routes[0].model_copy(update={"id": f"{town}-t{t}-{got:02d}"})
            out.append((rt, xy))
        if got < n:
            from kitti_lang.errors import KittiLangError

            raise KittiLangError(f"{town}: found only {got} of {n} distinct {t}-turn routes; use a larger town or another seed")
    return out
