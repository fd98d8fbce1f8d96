"""BEV grid conventions, projection rules (priority, heights, exclusivity), occupancy and rendering."""

from __future__ import annotations

import numpy as np
import pytest

from kitti_lang.bev import BevSpec, HeightRule, occupancy, one_hot, project, project_classes, project_labels
from kitti_lang.data.labels import BEV_CHANNELS, CHANNEL_INDEX, Taxonomy
from kitti_lang.errors import ConfigError, KittiLangError
from kitti_lang.frames import world2ego_points_2d

CH = CHANNEL_INDEX
G = -1.73  # ground height relative to the LiDAR


def test_default_grid_is_26m_ahead_6m_behind_16m_each_side():
    s = BevSpec()
    assert (s.rows, s.cols, s.resolution, s.ego_row, s.ego_col) == (128, 128, 0.25, 104, 64)
    assert (s.ahead_m, s.behind_m, s.left_m, s.right_m) == (26.0, 6.0, 16.0, 16.0)
    # row 0 is ahead, column 0 is left; the ego sits on the corner of cell (104, 64)
    rc = s.ego_xy_to_rowcol(np.array([[25.9, 15.9], [0.01, 0.01], [-0.01, -0.01], [-5.9, -15.9]]))
    assert rc.tolist() == [[0, 0], [103, 63], [104, 64], [127, 127]]
    assert not s.in_window(np.array([[26.01, 0.0], [0.0, 16.01], [-6.01, 0.0], [0.0, -16.01]])).any()


def test_rowcol_round_trip_and_cell_centres():
    s = BevSpec(resolution=0.5, rows=40, cols=30, ego_row=30, ego_col=15)
    r, c = np.meshgrid(np.arange(40), np.arange(30), indexing="ij")
    rc = np.stack([r, c], -1).reshape(-1, 2)
    xy = s.rowcol_to_ego_xy(rc)
    assert (s.ego_xy_to_rowcol(xy) == rc).all()
    assert np.allclose(s.rowcol_to_ego_xy([30, 15]), [-0.25, -0.25])


def test_world_affine_equals_world2ego_then_grid():
    s = BevSpec()
    rng = np.random.default_rng(0)
    P = rng.uniform(-500, 500, (1000, 2))
    for x, y, yaw in [(12.3, -40.1, 0.7), (-300.0, 250.0, -2.9), (0.0, 0.0, 0.0)]:
        M, o = s.world_to_rowcol_affine(x, y, yaw)
        ref = s.ego_xy_to_rowcol_f(world2ego_points_2d(P, x, y, yaw))
        assert np.allclose(P @ M + o, ref, atol=1e-9)
        # the window corners map onto the grid corners
        assert np.allclose(s.window_world(x, y, yaw) @ M + o, [[0, 0], [0, 128], [128, 128], [128, 0]], atol=1e-9)


def test_bad_inputs_name_the_problem():
    with pytest.raises(ConfigError, match="ego cell"):
        BevSpec(ego_row=500)
    with pytest.raises(ConfigError, match="resolution"):
        BevSpec(resolution=0)
    with pytest.raises(ConfigError, match="z_min < z_max"):
        HeightRule(z_min=1.0, z_max=0.0)
    with pytest.raises(KittiLangError, match=r"shape \(N, 3\)"):
        project_labels(np.zeros((5, 2)), np.zeros(5, np.uint8))
    with pytest.raises(KittiLangError, match="channel_idx with shape"):
        project_labels(np.zeros((5, 3)), np.zeros(4, np.uint8))
    with pytest.raises(KittiLangError, match="out of range"):
        project_labels(np.zeros((1, 3)), np.array([40], np.uint8))


def _pts(rows):
    a = np.array(rows, dtype=np.float64)
    return a[:, :3], a[:, 3].astype(np.uint8)


def test_priority_exclusivity_and_unobserved_cells():
    s = BevSpec()
    # one cell with road + vehicle + pedestrian, one with road + lane marking, one with road only
    P, ch = _pts([[10.1, 0.1, G, CH["road"]], [10.1, 0.1, -1.0, CH["vehicle"]], [10.15, 0.12, -1.0, CH["pedestrian"]],
                  [5.1, 2.1, G, CH["road"]], [5.1, 2.1, G, CH["lane_marking"]],
                  [3.1, -3.1, G, CH["road"]]])
    img = project_labels(P, ch, s)
    (r1, c1), (r2, c2), (r3, c3) = s.ego_xy_to_rowcol(P[[0, 3, 5], :2])
    assert img[r1, c1] == CH["pedestrian"] and img[r2, c2] == CH["lane_marking"] and img[r3, c3] == CH["road"]
    assert (img != 0).sum() == 3  # every other cell saw nothing: unlabelled
    oh = project(P, ch, s)
    assert oh.shape == (9, 128, 128) and oh.dtype == np.uint8 and (oh.sum(0) == 1).all()
    assert (oh.argmax(0) == img).all()


def test_custom_priority_is_honoured():
    s = BevSpec()
    P, ch = _pts([[10.1, 0.1, G, CH["road"]], [10.1, 0.1, G, CH["unlabelled"]]])
    assert project_labels(P, ch, s)[s.ego_xy_to_rowcol(P[:1, :2])[0][0], s.ego_xy_to_rowcol(P[:1, :2])[0][1]] == CH["road"]
    t = Taxonomy(priority=("pedestrian", "vehicle", "traffic_light", "pole", "building", "vegetation", "unlabelled",
                           "lane_marking", "road"))
    r, c = s.ego_xy_to_rowcol(P[:1, :2])[0]
    assert project_labels(P, ch, s, t)[r, c] == CH["unlabelled"]


def test_height_rule_ignores_canopy_over_road_but_keeps_signals():
    s = BevSpec()
    P, ch = _pts([[12.1, 0.1, G, CH["road"]], [12.1, 0.1, 2.5, CH["vegetation"]],  # canopy 4.2 m above the road
                  [8.1, 0.1, G, CH["road"]], [8.1, 0.1, 0.0, CH["vegetation"]],  # a bush 1.7 m tall
                  [6.1, -5.1, 3.0, CH["traffic_light"]],  # signal head 4.7 m up
                  [4.1, -5.1, -6.0, CH["building"]]])  # far below the ground: noise
    img = project_labels(P, ch, s)
    rc = s.ego_xy_to_rowcol(P[:, :2])
    assert img[tuple(rc[0])] == CH["road"]
    assert img[tuple(rc[2])] == CH["vegetation"]
    assert img[tuple(rc[4])] == CH["traffic_light"]
    assert img[tuple(rc[5])] == CH["unlabelled"]


def test_project_classes_uses_the_taxonomy():
    s = BevSpec()
    P = np.array([[10.1, 0.1, G], [10.1, 5.1, G], [10.1, 9.1, -1.0]])
    img = project_classes(P, np.array([44, 48, 252], np.uint16), s)  # parking, sidewalk, moving car
    rc = s.ego_xy_to_rowcol(P[:, :2])
    assert [img[tuple(x)] for x in rc] == [CH["road"], CH["unlabelled"], CH["vehicle"]]


def test_occupancy_free_ground_vs_obstacles():
    s = BevSpec()
    P = np.array([[10.1, 0.1, G], [10.1, 4.1, G], [10.1, 4.1, -1.0], [10.1, 8.1, 2.5]])
    occ = occupancy(P, s)
    rc = s.ego_xy_to_rowcol(P[:, :2])
    assert occ.shape == (2, 128, 128) and occ.dtype == np.uint8
    assert occ[:, rc[0][0], rc[0][1]].tolist() == [1, 0]  # ground only: free
    assert occ[:, rc[1][0], rc[1][1]].tolist() == [0, 1]  # something 0.7 m up: occupied
    assert occ[:, rc[3][0], rc[3][1]].tolist() == [0, 0]  # only an overhang: not observed
    assert occ.sum() == 2 and (occ.sum(0) <= 1).all()


def test_one_hot_every_cell_one_channel():
    L = np.random.default_rng(1).integers(0, 9, (16, 16)).astype(np.uint8)
    oh = one_hot(L)
    assert oh.shape == (len(BEV_CHANNELS), 16, 16) and (oh.sum(0) == 1).all() and (oh.argmax(0) == L).all()


def test_render_png_with_legend(tmp_path):
    from kitti_lang.bev.render import label_rgb, render_bev_png, render_occupancy_png

    s = BevSpec()
    P, ch = _pts([[10.1, 0.1, G, CH["road"]], [8.0, 6.0, 0.0, CH["building"]]])
    img = project_labels(P, ch, s)
    rgb = label_rgb(img)
    assert rgb.shape == (128, 128, 3) and tuple(rgb[tuple(s.ego_xy_to_rowcol(P[:1, :2])[0])]) == (255, 0, 255)
    out = render_bev_png(img, tmp_path / "b.png", s, "test")
    assert out.stat().st_size > 5000 and out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    out2 = render_occupancy_png(occupancy(P, s), tmp_path / "o.png", s)
    assert out2.stat().st_size > 3000
    with pytest.raises(KittiLangError, match="does not match the BEV grid"):
        render_bev_png(np.zeros((4, 4), np.uint8), tmp_path / "x.png", s)
