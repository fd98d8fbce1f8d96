"""`kitti-lang build-db` and `kitti-lang bev` on the real scans of KITTI 00."""

from __future__ import annotations

import numpy as np
import pytest

from kitti_lang.cli import main


def run_cli(capsys, *args) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as exc:
        main(list(args))
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


def test_build_db_then_cache_hit(capsys, real_root, tmp_path):
    code, out, err = run_cli(capsys, "build-db", "--seq", "00", "--root", str(real_root), "--cache-dir", str(tmp_path))
    assert code == 0, err
    assert "sequence 00: real KITTI" in out and "built: " in out and "3 registered (0..2) with gt poses" in out
    assert "3 unlabelled" in out
    code, out, err = run_cli(capsys, "build-db", "--seq", "00", "--root", str(real_root), "--cache-dir", str(tmp_path))
    assert code == 0 and "cache hit: " in out


def test_bev_writes_png_and_one_hot_npy(capsys, real_root, tmp_path):
    png, npy = tmp_path / "b.png", tmp_path / "b.npy"
    code, out, err = run_cli(capsys, "bev", "--seq", "00", "--root", str(real_root), "--frame", "0", "--yaw-offset", "15",
                             "--dx", "2", "--dy", "-1", "--png", str(png), "--npy", str(npy), "--cache-dir", str(tmp_path))
    assert code == 0, err
    assert "real KITTI" in out and "road" in out and f"wrote {png}" in out
    a = np.load(npy)
    assert a.shape == (9, 128, 128) and a.dtype == np.uint8 and (a.sum(0) == 1).all()
    assert png.read_bytes()[:4] == b"\x89PNG"
    code, out, err = run_cli(capsys, "bev", "--seq", "00", "--root", str(real_root), "--frame", "1", "--occupancy",
                             "--npy", str(npy), "--cache-dir", str(tmp_path))
    assert code == 0, err
    assert np.load(npy).shape == (2, 128, 128) and "free" in out


def test_bad_options_are_one_line_errors(capsys, real_root, tmp_path):
    code, out, err = run_cli(capsys, "build-db", "--seq", "00", "--root", str(real_root), "--frames", "3:6",
                             "--cache-dir", str(tmp_path))
    assert code == 1 and err.startswith("error: ") and "no SemanticKITTI label files" in err and "Traceback" not in err
    code, out, err = run_cli(capsys, "build-db", "--seq", "00", "--root", str(real_root), "--frames", "x:y",
                             "--cache-dir", str(tmp_path))
    assert code == 1 and "--frames" in err
    code, out, err = run_cli(capsys, "build-db", "--seq", "00", "--root", str(real_root), "--voxel", "-1",
                             "--cache-dir", str(tmp_path))
    assert code == 1 and "voxel_size" in err
    code, out, err = run_cli(capsys, "bev", "--seq", "00", "--root", str(real_root), "--frame", "99999",
                             "--cache-dir", str(tmp_path))
    assert code == 1 and "outside sequence" in err
