"""Every bad input gets one line naming the file and the problem, exit code 1, never a traceback."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from kitti_lang.cli import main


def run_cli(capsys, *args) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as exc:
        main(list(args))
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


def assert_one_line_error(code, err, *fragments):
    assert code == 1, err
    lines = [ln for ln in err.strip().splitlines() if ln.strip()]
    assert len(lines) == 1, err
    assert lines[0].startswith("error: ")
    assert "Traceback" not in err
    for f in fragments:
        assert f in lines[0], lines[0]


def test_good_partial_sequence_summary(capsys, full_root):
    code, out, err = run_cli(capsys, "check", "--seq", "00", "--root", str(full_root))
    assert code == 0, err
    assert "real KITTI" in out
    assert "4541 in times.txt, 6 scans present (partial: 6 of 4541 frames have scans), 3 with labels" in out
    assert "poses gt" in out and "4541 poses" in out and "3723" in out  # 00 is 3.7 km long
    assert "road" in out and "building" in out


def test_bundled_scans_summary(capsys, real_root):
    code, out, err = run_cli(capsys, "check", "--seq", "00", "--root", str(real_root))
    assert code == 0, err
    assert "bundled KITTI copy" in out
    assert "points/scan   min 123,924" in out


def test_missing_root(capsys, tmp_path):
    code, _, err = run_cli(capsys, "check", "--seq", "00", "--root", str(tmp_path / "nope"))
    assert_one_line_error(code, err, "nope", "no scans")


def test_missing_sequence_folder(capsys, full_root):
    code, _, err = run_cli(capsys, "check", "--seq", "03", "--root", str(full_root))
    assert_one_line_error(code, err, "sequences/03/velodyne", "no scans")


def test_bin_size_not_multiple_of_16(capsys, full_root):
    p = full_root / "sequences/00/velodyne/000004.bin"
    p.write_bytes(p.read_bytes()[:-6])
    code, _, err = run_cli(capsys, "check", "--seq", "00", "--root", str(full_root))
    assert_one_line_error(code, err, "000004.bin", "not a multiple of 16")


def test_label_count_differs(capsys, full_root):
    p = full_root / "sequences/00/labels/000001.label"
    p.write_bytes(p.read_bytes()[:-40])
    code, _, err = run_cli(capsys, "check", "--seq", "00", "--root", str(full_root))
    assert_one_line_error(code, err, "000001.label", "labels but the scan has")


def test_calib_without_tr(capsys, full_root):
    p = full_root / "sequences/00/calib.txt"
    p.write_text("\n".join(ln for ln in p.read_text().splitlines() if not ln.startswith("Tr")))
    code, _, err = run_cli(capsys, "check", "--seq", "00", "--root", str(full_root))
    assert_one_line_error(code, err, "calib.txt", "no 'Tr' line")


def test_pose_count_differs(capsys, full_root):
    p = full_root / "poses/00.txt"
    p.write_text("\n".join(p.read_text().splitlines()[:-3]) + "\n")
    code, _, err = run_cli(capsys, "check", "--seq", "00", "--root", str(full_root))
    assert_one_line_error(code, err, "poses/00.txt", "4538 poses but 4541 frames")


def test_nan_pose(capsys, full_root):
    p = full_root / "poses/00.txt"
    lines = p.read_text().splitlines()
    lines[10] = " ".join(["nan"] + lines[10].split()[1:])
    p.write_text("\n".join(lines) + "\n")
    code, _, err = run_cli(capsys, "check", "--seq", "00", "--root", str(full_root))
    assert_one_line_error(code, err, "poses/00.txt", "line 11", "NaN")


def test_non_rigid_pose(capsys, full_root):
    p = full_root / "poses/00.txt"
    lines = p.read_text().splitlines()
    v = np.array(lines[20].split(), float)
    v[0] *= 1.5  # stretch x
    lines[20] = " ".join(f"{x:.6e}" for x in v)
    p.write_text("\n".join(lines) + "\n")
    code, _, err = run_cli(capsys, "check", "--seq", "00", "--root", str(full_root))
    assert_one_line_error(code, err, "poses/00.txt", "line 21", "not rigid")


def test_missing_times_for_unbundled_sequence(capsys, full_root):
    (full_root / "sequences/00").rename(full_root / "sequences/22")
    (full_root / "sequences/22/calib.txt").unlink()  # kitti-lang bundles calib only for 00-21
    code, _, err = run_cli(capsys, "check", "--seq", "22", "--root", str(full_root))
    assert_one_line_error(code, err, "sequences/22/calib.txt", "not found")


def test_unreadable_sequences_yaml(capsys, monkeypatch, tmp_path, full_root):
    bad = tmp_path / "sequences.yaml"
    bad.write_text("kitti: [unclosed\n")
    monkeypatch.setenv("KITTI_LANG_SEQUENCES", str(bad))
    code, _, err = run_cli(capsys, "check", "--seq", "00", "--root", str(full_root))
    assert_one_line_error(code, err, "sequences.yaml", "not valid YAML")


def test_unknown_key_in_sequences_yaml(capsys, monkeypatch, tmp_path, full_root):
    bad = tmp_path / "sequences.yaml"
    bad.write_text('kitti:\n  "00": {frames: 4541, role: test, colour: red}\n')
    monkeypatch.setenv("KITTI_LANG_SEQUENCES", str(bad))
    code, _, err = run_cli(capsys, "check", "--seq", "00", "--root", str(full_root))
    assert_one_line_error(code, err, "sequences.yaml", "kitti.00.colour", "Extra inputs")


def test_bad_value_in_sequences_yaml(capsys, monkeypatch, tmp_path, full_root):
    bad = tmp_path / "sequences.yaml"
    bad.write_text('kitti:\n  "00": {frames: -3, role: test}\n')
    monkeypatch.setenv("KITTI_LANG_SEQUENCES", str(bad))
    code, _, err = run_cli(capsys, "check", "--seq", "00", "--root", str(full_root))
    assert_one_line_error(code, err, "sequences.yaml", "kitti.00.frames")


def test_real_process_prints_no_traceback(tmp_path):
    r = subprocess.run([sys.executable, "-m", "kitti_lang", "check", "--seq", "00", "--root", str(tmp_path)],
                       capture_output=True, text=True)
    assert r.returncode == 1
    assert r.stderr.count("\n") == 1 and r.stderr.startswith("error: ") and "Traceback" not in r.stderr
