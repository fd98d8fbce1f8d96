"""The route benchmark's job order: several town seeds in one pool, longest routes handed out first, rows back in
the canonical order (so pages do not depend on either)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from kitti_lang.eval import benchmark as bm
from kitti_lang.eval.benchmark import BenchmarkSettings, longest_first


class _Route:
    def __init__(self, rid: str, start: int, end: int):
        self.rid, self.start, self.end = rid, start, end

    def model_dump(self, mode: str = "json") -> dict:
        return {"id": self.rid, "start_frame": self.start, "end_frame": self.end}


def _fake_world(monkeypatch, handed_out: list):
    lengths = {"town1": [30, 90, 60], "town2": [50, 10]}

    def world(name):
        return None, None, SimpleNamespace(as_dict=lambda: {"kind": "town", "name": name})

    def routes(name, settings):
        base = name.split("-seed")[0]
        return [(_Route(f"{name}-r{i}", 5, 5 + n), np.zeros((n + 10, 2))) for i, n in enumerate(lengths[base])]

    def episode(job):
        town, model, route, _xy, _settings = job
        handed_out.append((route["id"], model))
        return {"town": town, "model": model, "route": route["id"]}

    monkeypatch.setattr(bm, "_world", world)
    monkeypatch.setattr(bm, "make_routes", routes)
    monkeypatch.setattr(bm, "episode_job", episode)


def test_longest_first_keeps_towns_in_order_and_sorts_within_each():
    def job(town, n):
        return (town, "cnn-d", {"start_frame": 3, "end_frame": 3 + n}, None, None)

    work = [job("a", 5), job("a", 9), job("b", 20), job("a", 9), job("b", 1)]
    assert longest_first(work) == [1, 3, 0, 2, 4]  # town a (9, 9 in job order, 5), then town b (20, 1)


def test_several_seeds_in_one_pool_give_each_seeds_rows_in_canonical_order(monkeypatch):
    handed_out: list = []
    _fake_world(monkeypatch, handed_out)
    a = BenchmarkSettings(towns=["town1", "town2"], models=["cnn-d", "ed"], town_seed=7)
    b = BenchmarkSettings(towns=["town1"], models=["cnn-d"], town_seed=11)
    (da, sa), (db, sb) = bm.run_benchmarks([a, b])
    # rows: route order, then model order, per settings; sources per settings, by town
    assert list(da["route"]) == [f"town1-seed7-r{i}" for i in (0, 0, 1, 1, 2, 2)] + \
        [f"town2-seed7-r{i}" for i in (0, 0, 1, 1)]
    assert list(da["model"]) == ["cnn-d", "ed"] * 5
    assert list(db["route"]) == [f"town1-seed11-r{i}" for i in range(3)]
    assert set(sa) == {"town1", "town2"} and sa["town1"]["name"] == "town1-seed7" and set(sb) == {"town1"}
    # handed out: town by town, longest route first (town1: 90, 60, 30; town2: 50, 10)
    assert [r for r, _ in handed_out[:6]] == ["town1-seed7-r1"] * 2 + ["town1-seed7-r2"] * 2 + ["town1-seed7-r0"] * 2
    assert [r for r, _ in handed_out[6:10]] == ["town2-seed7-r0"] * 2 + ["town2-seed7-r1"] * 2
    # one settings alone gives the same rows as within the pool
    handed_out.clear()
    alone, src = bm.run_benchmark(a)
    assert alone.equals(da) and src == sa
