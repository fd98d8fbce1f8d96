"""`kitti-lang replay` checks the annotated routes against the world it drives in, not only the clean twin."""

from __future__ import annotations

from types import SimpleNamespace

from kitti_lang.replay.annotations import load_annotations
from kitti_lang.replay.drivable import twin_drive
from kitti_lang.replay.run import not_drivable_here
from kitti_lang.synth.twin import TwinSettings, twin_road_graph
from kitti_lang.truth.roadgraph import road_graph_path


def _world(tmp_path, graph, V):
    p = road_graph_path(tmp_path, "08")
    p.parent.mkdir(parents=True)
    graph.save(p)
    return SimpleNamespace(root=tmp_path, seq="08", velo2world=lambda poses="gt": V)


def test_a_world_with_other_side_streets_is_reported_per_route(tmp_path):
    import numpy as np

    xy, clean = twin_drive("08")
    V = np.zeros((len(xy), 4, 4))
    V[:, :2, 3] = xy
    ann = load_annotations("08")
    assert not_drivable_here(ann, _world(tmp_path / "a", clean, V)) == []
    # another seed draws other side streets (as a street profile's offset did before the twins kept one network)
    other = _world(tmp_path / "b", twin_road_graph(V, TwinSettings(), 1, {}), V)
    lines = not_drivable_here(ann, other)
    assert lines and all("not drivable as written here" in x for x in lines)
    assert {x.split()[1] for x in lines} <= {r.id for r in ann.routes}
    one = not_drivable_here(ann, other, route=lines[0].split()[1])
    assert one and {x.split()[1] for x in one} == {lines[0].split()[1]}
    # real KITTI has no road graph: nothing to check
    assert not_drivable_here(ann, SimpleNamespace(root=tmp_path / "none", seq="08", velo2world=lambda poses="gt": V)) == []
