"""Build jobs that the executors run (eval/builds.py): `train wgn --jobs/--executor` builds ahead exactly the
datasets that training then reads from the cache (no Ray instance needed)."""

from __future__ import annotations

import types

from kitti_lang.bev import BevSpec
from kitti_lang.eval.builds import train_data_requests


def test_train_data_requests_are_the_datasets_train_reads(monkeypatch, tmp_path):
    import kitti_lang.waypoint.pipeline as pipeline
    import kitti_lang.waypoint.train as train_mod
    from kitti_lang.waypoint.settings import FinetuneSettings, preset

    calls = []

    class Data:
        meta: dict = {}

        def __len__(self):
            return 0

        def summary(self):
            return {"labels_by_option": {}}

    def cached_world_data(w, n, sampling, labels, spec, seed, yaws, lateral, progress):
        calls.append((w.name, n, sampling, labels, spec.as_dict(), seed, yaws, lateral))
        return Data(), "key"

    monkeypatch.setattr(pipeline, "cached_world_data", cached_world_data)
    monkeypatch.setattr(pipeline, "open_world", lambda name, progress=None: types.SimpleNamespace(
        name=name, source={}, describe=lambda: name))
    monkeypatch.setattr(pipeline.WgnData, "concat", staticmethod(lambda parts: parts[0]))
    monkeypatch.setattr(train_mod, "train_net", lambda *a, **k: types.SimpleNamespace(
        net=None, seconds=0.0, n_train=0, n_val=0, history=[]))
    monkeypatch.setattr(pipeline.checkpoint, "save", lambda *a, **k: tmp_path)
    s = preset("cnn-d")
    s = s.model_copy(update={"data": s.data.model_copy(update={"worlds": ("town1", "town1-seed13")}),
                             "finetune": (s.finetune or FinetuneSettings()).model_copy(update={"worlds": ("05", "06")})})
    pipeline.train(s, tmp_path)
    want = [(r[0], r[1], r[2], r[3], r[4].as_dict(), r[5], r[6], r[7]) for r in train_data_requests(s, BevSpec())]
    assert len(calls) == 4 and calls == want
    assert [c[5] for c in calls] == [s.data.seed, s.data.seed + 1, pipeline.FINETUNE_SEED, pipeline.FINETUNE_SEED + 1]
