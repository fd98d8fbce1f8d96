"""Hostile inputs (issue 15): every bad option, file or fault ends in exit status != 0 with one line naming
the option or file, never a traceback, and never changes the user's data (md5 of the inputs before/after).

All cases run in-process and are refused before any real work, so the file takes seconds."""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from kitti_lang.cli import main

from .conftest import SHARED_KITTI


# ---- helpers ---------------------------------------------------------------------------------------------
def run_cli(capsys, *args) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as exc:
        main([str(a) for a in args])
    out = capsys.readouterr()
    code = exc.value.code
    return (0 if code is None else code), out.out, out.err


def assert_refused(code: int, out: str, err: str, *fragments: str) -> str:
    """Exit status != 0, no traceback, exactly one 'error:' line, naming every fragment."""
    assert code != 0, out + err
    assert "Traceback" not in out + err, out + err
    lines = [ln for ln in err.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1, err
    for f in fragments:
        assert f in lines[0], lines[0]
    assert "unexpected" not in lines[0], lines[0]  # a one-line error, but from the safety net: a bug
    return lines[0]


def tree_md5(root: Path) -> dict[str, str]:
    root = Path(root)
    if root.is_file():
        return {root.name: hashlib.md5(root.read_bytes()).hexdigest()}
    return {p.relative_to(root).as_posix(): hashlib.md5(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture
def a_file(tmp_path) -> Path:
    p = tmp_path / "a-file.txt"
    p.write_text("a file, not a folder\n")
    return p


@pytest.fixture
def real_copy(tmp_path, real_root) -> Path:
    """A real KITTI root (6 scans of 00, labels, calib, times, poses) the test may damage."""
    root = tmp_path / "real"
    seq = root / "sequences" / "00"
    shutil.copytree(real_root / "sequences" / "00", seq)
    shutil.copy(SHARED_KITTI / "sequences" / "00" / "calib.txt", seq / "calib.txt")
    shutil.copy(SHARED_KITTI / "sequences" / "00" / "times.txt", seq / "times.txt")
    (root / "poses").mkdir()
    shutil.copy(SHARED_KITTI / "poses" / "00.txt", root / "poses" / "00.txt")
    return root


def fake_twin(root: Path, seq: str = "04", seed: int = 0, with_scans: int = 2) -> Path:
    """A folder that looks like a kitti-lang twin (synth.json and poses), without simulating anything."""
    d = root / "sequences" / seq
    (d / "velodyne").mkdir(parents=True)
    (d / "synth.json").write_text(json.dumps({"generator": "synth-1", "kind": "twin", "seq": seq, "seed": seed,
                                              "frames": {"total": 271, "with_scans": with_scans, "first": 0,
                                                         "last": 15, "step": 15}}))
    (root / "poses").mkdir(exist_ok=True)
    shutil.copy(SHARED_KITTI / "poses" / f"{seq}.txt", root / "poses" / f"{seq}.txt")
    return root


# ---- option validation: sweep and benchmark ---------------------------------------------------------------
SWEEP_BAD = [
    (["--angles", "abc"], ["--angles", "'abc' is not a number"]),
    (["--angles", ""], ["--angles", "got nothing"]),
    (["--angles", ",,"], ["--angles", "got nothing"]),
    (["--angles", "nan"], ["--angles", "finite"]),
    (["--angles", "0,inf"], ["--angles", "finite"]),
    (["--angles", "10,10"], ["--angles", "more than once"]),
    (["--lateral", "left"], ["--lateral", "not a number"]),
    (["--lateral", ""], ["--lateral", "got nothing"]),
    (["--seeds", "0"], ["--seeds", "greater than or equal to 1"]),
    (["--seeds", "-3"], ["--seeds", "greater than or equal to 1"]),
    (["--seqs", ""], ["--seqs", "got nothing"]),
    (["--seqs", ","], ["--seqs", "got nothing"]),
    (["--seqs", "00,00"], ["--seqs", "more than once"]),
    (["--seqs", "0,00"], ["--seqs", "more than once"]),
    (["--models", ","], ["--models", "got nothing"]),
    (["--models", "cnn-x"], ["--models", "unknown model 'cnn-x'"]),
    (["--models", "cnn-d,cnn-d"], ["--models", "more than once"]),
    (["--jobs", "0"], ["--jobs 0"]),
    (["--jobs", "-4"], ["--jobs -4"]),
]


@pytest.mark.parametrize("args,frags", SWEEP_BAD, ids=[" ".join(a) or "empty" for a, _ in SWEEP_BAD])
def test_sweep_refuses_bad_options(capsys, tmp_path, args, frags):
    code, out, err = run_cli(capsys, "sweep", *args, "--out", tmp_path / "reports")
    assert_refused(code, out, err, *frags)
    assert not (tmp_path / "reports").exists()  # refused before anything was made


@pytest.mark.parametrize("sub", ["", "sub"])
def test_sweep_refuses_out_file(capsys, a_file, sub):
    out_path = a_file / sub if sub else a_file
    code, out, err = run_cli(capsys, "sweep", "--out", out_path)
    assert_refused(code, out, err, "--out", str(a_file))
    assert a_file.read_text() == "a file, not a folder\n"


BENCH_BAD = [
    (["--towns", ""], ["--towns", "got nothing"]),
    (["--towns", ","], ["--towns", "got nothing"]),
    (["--towns", "town1,town1"], ["--towns", "more than once"]),
    (["--towns", "town9"], ["--towns", "town9"]),
    (["--models", ","], ["--models", "got nothing"]),
    (["--models", "ed,nosem"], ["--models", "unknown model 'nosem'"]),
    (["--jobs", "0"], ["--jobs 0"]),
    (["--jobs", "-1"], ["--jobs -1"]),
    (["--town-seed", "-5"], ["--towns", "seed-5"]),
]


@pytest.mark.parametrize("args,frags", BENCH_BAD, ids=[" ".join(a) or "empty" for a, _ in BENCH_BAD])
def test_benchmark_refuses_bad_options(capsys, tmp_path, args, frags):
    code, out, err = run_cli(capsys, "benchmark", *args, "--out", tmp_path / "reports")
    assert_refused(code, out, err, *frags)


@pytest.mark.parametrize("sub", ["", "sub"])
def test_benchmark_refuses_out_file(capsys, a_file, sub):
    code, out, err = run_cli(capsys, "benchmark", "--out", a_file / sub if sub else a_file)
    assert_refused(code, out, err, "--out", str(a_file))


# ---- the cache ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("days", ["-1", "nan", "inf", "-inf", "-0.5"])
def test_cache_refuses_bad_older_than(capsys, days):
    code, out, err = run_cli(capsys, "cache", "--older-than", days)
    assert_refused(code, out, err, "--older-than")


CACHE_USERS = [
    ["cache"],
    ["cache", "--clean"],
    ["check", "--seq", "04"],
    ["replay", "--seq", "04", "--out", "{tmp}/runs"],
    ["bev", "--seq", "04", "--frame", "0", "--png", "{tmp}/b.png"],
    ["sweep", "--seqs", "04", "--out", "{tmp}/rep"],
    ["build-db", "--seq", "04"],
    ["poses", "--seq", "04", "--poses", "gt"],
    ["benchmark", "--towns", "town1", "--out", "{tmp}/rep"],
]


@pytest.mark.parametrize("argv", CACHE_USERS, ids=lambda a: " ".join(a[:2]))
@pytest.mark.parametrize("shape", ["file", "below-a-file"])
def test_cache_env_pointing_at_a_file(capsys, monkeypatch, tmp_path, a_file, argv, shape):
    monkeypatch.setenv("KITTI_LANG_CACHE", str(a_file if shape == "file" else a_file / "cache"))
    monkeypatch.setenv("KITTI_ROOT", str(tmp_path / "no-kitti-here"))
    before = tree_md5(a_file)
    code, out, err = run_cli(capsys, *[a.format(tmp=tmp_path) for a in argv])
    assert_refused(code, out, err, "KITTI_LANG_CACHE", str(a_file))
    assert tree_md5(a_file) == before


@pytest.mark.parametrize("shape", ["file", "below-a-file"])
def test_annotate_reads_no_cache_and_leaves_a_bad_cache_env_alone(capsys, monkeypatch, tmp_path, a_file, shape):
    """annotate derives the twin's road graph from the bundled poses (no scans, no cache entry): a cache
    variable naming a file is no reason to refuse it, and the file is not touched."""
    monkeypatch.setenv("KITTI_LANG_CACHE", str(a_file if shape == "file" else a_file / "cache"))
    before = tree_md5(a_file)
    code, out, err = run_cli(capsys, "annotate", "--seq", "04", "--out", tmp_path / "a.yaml")
    assert code == 0 and "Traceback" not in out + err, out + err
    assert (tmp_path / "a.yaml").is_file() and tree_md5(a_file) == before


def _cache_tree(root: Path) -> None:
    (root / "projects" / "thesis").mkdir(parents=True)
    (root / "projects" / "thesis" / "main.tex").write_text("\\documentclass{article}\n")
    (root / "notes.txt").write_text("mine\n")
    (root / "twins" / "my-own-folder").mkdir(parents=True)
    (root / "twins" / "my-own-folder" / "keep.bin").write_bytes(b"\x00" * 10)
    (root / "mapdb" / "00-gt-0123456789abcdef").mkdir(parents=True)  # hashed name but no meta.json: not ours
    (root / "mapdb" / "00-gt-0123456789abcdef" / "data.npy").write_bytes(b"x")
    (root / "poses" / "kiss-icp").mkdir(parents=True)
    (root / "poses" / "kiss-icp" / "readme.md").write_text("mine\n")


def test_cache_clean_removes_only_its_own_entries(capsys, monkeypatch, tmp_path):
    cache = tmp_path / "cache"
    _cache_tree(cache)
    foreign = tree_md5(cache)
    own = cache / "twins" / "04-0123456789abcdef"
    (own / "sequences" / "04").mkdir(parents=True)
    (own / "sequences" / "04" / "synth.json").write_text("{}")
    db = cache / "mapdb" / "04-gt-fedcba9876543210"
    db.mkdir()
    (db / "meta.json").write_text("{}")
    npz = cache / "poses" / "kiss-icp" / "00-0123456789abcdef.npz"
    npz.write_bytes(b"npz")
    dead = cache / "twins" / ".tmp-04-0123456789abcdef-p999999999-abcdefgh"
    dead.mkdir()
    alive = cache / "twins" / f".tmp-05-0123456789abcdef-p{os.getpid()}-abcdefgh"
    alive.mkdir()
    link = cache / "towns"
    link.mkdir()
    (link / "town1-0123456789abcdef").symlink_to(tmp_path / "elsewhere", target_is_directory=True)
    (tmp_path / "elsewhere" / "sequences" / "x").mkdir(parents=True)
    (tmp_path / "elsewhere" / "sequences" / "x" / "synth.json").write_text("{}")
    jit = cache / "numba" / f"language_{'ab' * 20}"  # numba's compiled NLE decoder (language/compiled.py)
    jit.mkdir(parents=True)
    (jit / "compiled.greedy_many-290.py311.nbi").write_bytes(b"index")
    (cache / "numba" / "notes.txt").write_text("mine\n")
    monkeypatch.setenv("KITTI_LANG_CACHE", str(cache))
    code, out, err = run_cli(capsys, "cache", "--clean")
    assert code == 0, err
    assert (cache / "numba" / "notes.txt").read_text() == "mine\n"
    for p in (own, db, npz, dead, jit):
        assert not p.exists(), p
        assert f"{p.relative_to(cache).as_posix()}" in out and "removed" in out
    assert alive.exists() and (tmp_path / "elsewhere" / "sequences" / "x" / "synth.json").exists()
    assert (link / "town1-0123456789abcdef").is_symlink()
    after = tree_md5(cache)
    assert {k: v for k, v in after.items() if k in foreign} == foreign  # every foreign file, byte-identical
    assert "projects" in out and "left alone" in out


def test_cache_clean_older_than_keeps_young_entries(capsys, monkeypatch, tmp_path):
    cache = tmp_path / "cache"
    own = cache / "twins" / "04-0123456789abcdef"
    (own / "sequences" / "04").mkdir(parents=True)
    (own / "sequences" / "04" / "synth.json").write_text("{}")
    monkeypatch.setenv("KITTI_LANG_CACHE", str(cache))
    code, out, err = run_cli(capsys, "cache", "--clean", "--older-than", "3")
    assert code == 0 and own.exists()
    old = 10 * 86400
    os.utime(own, (own.stat().st_atime - old, own.stat().st_mtime - old))
    code, out, err = run_cli(capsys, "cache", "--clean", "--older-than", "3")
    assert code == 0 and not own.exists() and "removed" in out


def _world(cache: Path, kind: str, name: str, generator: str) -> Path:
    d = cache / kind / name
    (d / "sequences" / "04").mkdir(parents=True)
    (d / "sequences" / "04" / "synth.json").write_text(json.dumps({"generator": generator}))
    return d


def _built(cache: Path, kind: str, name: str, **source) -> Path:
    d = cache / kind / name
    d.mkdir(parents=True)
    (d / "meta.json").write_text(json.dumps({"source": {k: str(v) for k, v in source.items()}}))
    return d


def test_cache_clean_stale_removes_old_generator_worlds_and_what_was_built_from_them(capsys, monkeypatch, tmp_path):
    from kitti_lang.synth.build import GENERATOR_VERSION

    cache = tmp_path / "cache"
    old = _world(cache, "twins", "04-0123456789abcdef", "synth-0")
    cur = _world(cache, "twins", "04-fedcba9876543210", GENERATOR_VERSION)
    old_town = _world(cache, "towns", "town1-seed7-0123456789abcdef", "synth-0")
    db_old = _built(cache, "mapdb", "04-gt-0123456789abcdef", root=old)
    db_cur = _built(cache, "mapdb", "04-gt-fedcba9876543210", root=cur)
    db_gone = _built(cache, "mapdb", "05-gt-0123456789abcdef", root=cache / "twins" / "05-0123456789abcdef")
    db_real = _built(cache, "mapdb", "00-gt-0123456789abcdef", root=tmp_path / "kitti")  # real KITTI: not ours
    ds_old = _built(cache, "datasets", "04@kitti-0123456789abcdef", root=old, mapdb=db_old)
    ds_cur = _built(cache, "datasets", "04@kitti-fedcba9876543210", root=cur, mapdb=db_cur)
    monkeypatch.setenv("KITTI_LANG_CACHE", str(cache))
    code, out, err = run_cli(capsys, "cache")
    assert code == 0, err
    assert "left alone" not in out  # '<world>@<profile>-<hash>' datasets are recognised as kitti-lang's
    assert f"stale: generator synth-0 (this code writes {GENERATOR_VERSION})" in out
    assert "--clean --stale" in out
    code, out, err = run_cli(capsys, "cache", "--clean", "--stale")
    assert code == 0, err
    for p in (old, old_town, db_old, db_gone, ds_old):
        assert not p.exists(), p
    for p in (cur, db_cur, db_real, ds_cur):
        assert p.exists(), p
    assert "which is gone" in out and "which is stale" in out


def test_stale_build_folders_of_dead_processes_are_cleaned(tmp_path):
    from kitti_lang.synth.build import _cached_build

    final = tmp_path / "twins" / "04-0123456789abcdef"
    final.parent.mkdir(parents=True)
    dead = final.parent / f".tmp-{final.name}-p999999999-abcdefgh"
    (dead / "sequences" / "04").mkdir(parents=True)
    other = final.parent / f".tmp-{final.name}-p{os.getpid()}-running"
    other.mkdir()

    def build(tmp: Path):
        (tmp / "sequences" / "04").mkdir(parents=True)
        (tmp / "sequences" / "04" / "synth.json").write_text("{}")

    assert _cached_build(final, build) == final
    assert not dead.exists() and other.exists()
    assert [p.name for p in final.parent.iterdir() if p.name.startswith(".tmp-")] == [other.name]


# ---- twin / town output roots --------------------------------------------------------------------------------
def test_twin_refuses_a_real_kitti_root_and_leaves_it_byte_identical(capsys, real_copy):
    before = tree_md5(real_copy)
    for seq in ("00", "04"):
        code, out, err = run_cli(capsys, "twin", "--seq", seq, "--out", real_copy, "--frames", "0:6:1")
        assert_refused(code, out, err, str(real_copy), "did not write", "sequences/00")
    assert tree_md5(real_copy) == before
    assert sorted(p.name for p in real_copy.iterdir()) == ["poses", "sequences"]


@pytest.mark.parametrize("stray", ["notes.txt", "sequences/07/velodyne/000000.bin", "poses/99.txt", "data/x.bin",
                                   ".tmp-thesis/draft.tex", ".tmp-04-p999999999-x/thesis.tex"])
def test_twin_refuses_roots_holding_foreign_files(capsys, tmp_path, stray):
    root = fake_twin(tmp_path / "root", "04")
    p = root / stray
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_bytes(b"user data")
    before = tree_md5(root)
    code, out, err = run_cli(capsys, "twin", "--seq", "05", "--out", root, "--frames", "0:30:15")
    assert_refused(code, out, err, str(root), "did not write")
    assert tree_md5(root) == before


@pytest.mark.parametrize("args,frag", [(["--seed", "1"], "seed 0 there, 1 asked"),
                                       (["--frames", "0:30:10"], "frames"),
                                       (["--frames", "0:271:1"], "frames")])
def test_twin_refuses_to_mix_a_different_build_into_a_twin(capsys, tmp_path, args, frag):
    root = fake_twin(tmp_path / "root", "04", seed=0)
    before = tree_md5(root)
    code, out, err = run_cli(capsys, "twin", "--seq", "04", "--out", root, "--frames", "0:30:15", *args)
    assert_refused(code, out, err, "synth.json", frag)
    assert tree_md5(root) == before


@pytest.mark.parametrize("cmd", [["twin", "--seq", "04"], ["town", "--seed", "3"]])
@pytest.mark.parametrize("shape", ["file", "below-a-file"])
def test_synthetic_out_that_is_a_file(capsys, a_file, cmd, shape):
    code, out, err = run_cli(capsys, *cmd, "--out", a_file if shape == "file" else a_file / "x")
    assert_refused(code, out, err, str(a_file))
    assert a_file.read_text() == "a file, not a folder\n"


TWIN_BAD = [
    (["--seq", "22"], "digital twins exist for KITTI 00-21"),
    (["--seq", "town1"], "digital twins exist"),
    (["--frames", "5:1"], "selects no frame"),
    (["--frames", "a:b"], "--frames"),
    (["--frames", "0:10:0"], "--frames"),
    (["--frames", "0:10:-2"], "--frames"),
    (["--frames", "1:2:3:4"], "--frames"),
    (["--frames", "999:1000"], "selects no frame"),
]


@pytest.mark.parametrize("args,frag", TWIN_BAD, ids=[" ".join(a) for a, _ in TWIN_BAD])
def test_twin_refuses_bad_options(capsys, tmp_path, args, frag):
    argv = ["twin", "--out", tmp_path / "out"] + (["--seq", "04"] if "--seq" not in args else []) + args
    code, out, err = run_cli(capsys, *argv)
    assert_refused(code, out, err, frag)
    assert not any((tmp_path / "out").glob("sequences/*"))


TOWN_BAD = [
    (["--seed", "3", "--traffic-light-share", "2"], "--traffic-light-share"),
    (["--seed", "3", "--traffic-light-share", "-0.1"], "--traffic-light-share"),
    (["--seed", "3", "--size", "10"], "--size"),
    (["--name", "town1", "--seed", "3"], "exactly one of --name"),
    ([], "exactly one of --name"),
    (["--name", "nowhere"], "no town 'nowhere'"),
    (["--seed", "3", "--frames", "0"], "--frames"),
]


@pytest.mark.parametrize("args,frag", TOWN_BAD, ids=[" ".join(a) or "none" for a, _ in TOWN_BAD])
def test_town_refuses_bad_options(capsys, tmp_path, args, frag):
    code, out, err = run_cli(capsys, "town", "--out", tmp_path / "out", *args)
    line = assert_refused(code, out, err, frag)
    assert "errors.pydantic.dev" not in line


def test_interrupted_twin_leaves_the_root_as_it_was(monkeypatch, tmp_path):
    """Ctrl-C while scans are simulated: no sequence appears, no temporary folder stays."""
    import kitti_lang.synth.build as build
    import kitti_lang.synth.scenery as scenery

    class World:
        stats = {}

    monkeypatch.setattr(scenery, "build_world", lambda *a, **k: World())

    def interrupted(world, poses, frames, writer, *a, **k):
        (writer.seq_dir / "velodyne" / "000000.bin").write_bytes(b"\x00" * 16)
        raise KeyboardInterrupt

    monkeypatch.setattr(build, "_simulate", interrupted)
    root = fake_twin(tmp_path / "root", "05")
    before = tree_md5(root)
    with pytest.raises(KeyboardInterrupt):
        build.build_twin("04", root, slice(0, 30, 15))
    assert tree_md5(root) == before
    assert not any(p.name.startswith(".tmp-") for p in root.iterdir())


def test_an_unfinished_build_is_never_read_as_data(capsys, tmp_path, real_root):
    from kitti_lang.synth.writer import INCOMPLETE

    tmp = tmp_path / "T" / ".tmp-03-p1-abc"  # what an interrupted `twin --out T` leaves
    seq = tmp / "sequences" / "03"
    (seq / "velodyne").mkdir(parents=True)
    shutil.copy(real_root / "sequences" / "00" / "velodyne" / "000000.bin", seq / "velodyne" / "000000.bin")
    (seq / "velodyne" / "000001.bin").write_bytes(b"\x00" * 17)  # truncated
    (seq / INCOMPLETE).write_text("building\n")
    for root in (tmp, tmp_path / "T"):
        code, out, err = run_cli(capsys, "check", "--seq", "03", "--root", root)
        assert code != 0 and "Traceback" not in err
        assert "real KITTI" not in out
    code, out, err = run_cli(capsys, "check", "--seq", "03", "--root", tmp)
    assert_refused(code, out, err, INCOMPLETE, "unfinished kitti-lang build")


def test_check_refuses_a_twin_whose_scans_differ_from_synth_json(capsys, real_copy):
    (real_copy / "sequences" / "00" / "synth.json").write_text(json.dumps(
        {"kind": "twin", "seq": "00", "seed": 0, "frames": {"total": 4541, "with_scans": 28}}))
    code, out, err = run_cli(capsys, "check", "--seq", "00", "--root", real_copy)
    assert_refused(code, out, err, "synth.json", "records 28 scans, but 6 are present")


def test_scan_workers_die_with_their_parent():
    """SIGKILL of a twin's parent process: its scan workers stop at once (PR_SET_PDEATHSIG), not ~25 s later."""
    import signal
    import time

    from kitti_lang.synth.build import _die_with_parent
    from kitti_lang.synth.writer import stale_tmp, tmp_owner_pid

    r, w = os.pipe()
    parent = os.fork()
    if parent == 0:  # the `kitti-lang twin` process
        try:
            worker = os.fork()
            if worker == 0:  # one scan worker
                _die_with_parent(os.getppid())
                os.write(w, f"{os.getpid()}\n".encode())
                time.sleep(60)
            time.sleep(60)
        finally:
            os._exit(0)
    worker = int(os.read(r, 64).decode().strip())
    os.kill(parent, signal.SIGKILL)
    os.waitpid(parent, 0)

    def alive(pid):
        try:
            return Path(f"/proc/{pid}/status").read_text().split("State:")[1].split()[0] not in ("Z", "X")
        except (FileNotFoundError, IndexError):
            return False

    t0 = time.time()
    try:
        while alive(worker) and time.time() - t0 < 5:
            time.sleep(0.02)
        assert not alive(worker), "the worker outlived its parent"
        assert time.time() - t0 < 2
    finally:
        try:
            os.kill(worker, signal.SIGKILL)
        except ProcessLookupError:
            pass
    assert tmp_owner_pid(".tmp-04-p123-abc") == 123 and tmp_owner_pid(".tmp-04-abc") is None
    assert stale_tmp(Path(".tmp-04-p999999999-x")) and not stale_tmp(Path(f".tmp-04-p{os.getpid()}-x"))


# ---- check: bad data ---------------------------------------------------------------------------------------
def _poison(root: Path, frame: int, value: float, col: int = 0) -> None:
    p = root / "sequences" / "00" / "velodyne" / f"{frame:06d}.bin"
    a = np.fromfile(p, np.float32).reshape(-1, 4)
    a[len(a) // 2, col] = value
    a.tofile(p)


@pytest.mark.parametrize("frame,value,col", [(0, np.nan, 0), (3, np.inf, 1), (5, -np.inf, 2), (4, np.nan, 2)])
def test_check_refuses_nan_and_inf_in_any_scan(capsys, real_copy, frame, value, col):
    _poison(real_copy, frame, value, col)
    before = tree_md5(real_copy)
    code, out, err = run_cli(capsys, "check", "--seq", "00", "--root", real_copy)
    assert_refused(code, out, err, f"{frame:06d}.bin", "NaN or infinite")
    assert tree_md5(real_copy) == before


@pytest.mark.parametrize("cut", [1, 6, 15])
def test_check_refuses_truncated_scans(capsys, real_copy, cut):
    p = real_copy / "sequences" / "00" / "velodyne" / "000002.bin"
    p.write_bytes(p.read_bytes()[:-cut])
    code, out, err = run_cli(capsys, "check", "--seq", "00", "--root", real_copy)
    assert_refused(code, out, err, "000002.bin", "not a multiple of 16")


@pytest.mark.parametrize("cid", [999, 300, 65535])
def test_check_warns_about_unknown_class_ids(capsys, real_copy, cid):
    p = real_copy / "sequences" / "00" / "labels" / "000001.label"
    lab = np.fromfile(p, np.uint32)
    lab[:10] = cid
    lab.tofile(p)
    code, out, err = run_cli(capsys, "check", "--seq", "00", "--root", real_copy)
    assert code == 0 and "Traceback" not in err
    assert f"class id {cid} is not a SemanticKITTI class" in err and "000001.label" in err


def _sequences_yaml(tmp_path: Path, text: str | bytes) -> Path:
    p = tmp_path / "sequences.yaml"
    p.write_bytes(text if isinstance(text, bytes) else text.encode())
    return p


def test_sequences_yaml_frame_count_must_match_the_data(capsys, monkeypatch, tmp_path, real_copy):
    from kitti_lang.config import sequences_path

    text = sequences_path().read_text().replace('"00": {frames: 4541', '"00": {frames: 100')
    p = _sequences_yaml(tmp_path, text)
    monkeypatch.setenv("KITTI_LANG_SEQUENCES", str(p))
    before = tree_md5(p)
    code, out, err = run_cli(capsys, "check", "--seq", "00", "--root", real_copy)
    assert_refused(code, out, err, str(p), "kitti.00.frames is 100", "4541")
    assert tree_md5(p) == before


SEQ_YAML_BAD = [
    (b"\x89PNG\r\n\x1a\n\x00\x00\xff\xfe", "not a UTF-8 text file"),
    (b"- just\n- a list\n", "mapping"),
    (b"kitti: {'00': {frames: -1, role: test}}\n", "kitti.00.frames"),
    (b"kitti: {'0': {frames: 5, role: test}}\n", "two digits"),
    (b"kitti: {'00': {frames: 5, role: boss}}\n", "kitti.00.role"),
    (b"kitti: [unclosed\n", "not valid YAML"),
    (b"kitti: {}\nextra_key: 1\n", "extra_key"),
]


@pytest.mark.parametrize("text,frag", SEQ_YAML_BAD, ids=[f for _, f in SEQ_YAML_BAD])
def test_bad_sequences_yaml(capsys, monkeypatch, tmp_path, real_copy, text, frag):
    p = _sequences_yaml(tmp_path, text)
    monkeypatch.setenv("KITTI_LANG_SEQUENCES", str(p))
    code, out, err = run_cli(capsys, "check", "--seq", "00", "--root", real_copy)
    assert_refused(code, out, err, str(p), frag)
    assert p.read_bytes() == text


# ---- annotations -------------------------------------------------------------------------------------------
def _ann(tmp_path: Path, edit) -> Path:
    import yaml

    from kitti_lang.replay.annotations import annotations_dir

    raw = yaml.safe_load((annotations_dir() / "04.yaml").read_text())
    edit(raw)
    p = tmp_path / "04.yaml"
    p.write_text(yaml.safe_dump(raw, sort_keys=False))
    return p


def _dup(raw):
    raw["routes"].append(dict(raw["routes"][0]))


def _wp(**kw):
    def edit(raw):
        raw["routes"][0]["waypoints"][0].update(kw)
    return edit


def _route(**kw):
    def edit(raw):
        raw["routes"][0].update(kw)
    return edit


ANN_BAD = [
    ("duplicate-id", _dup, "appears twice"),
    ("empty-routes", lambda r: r.update(routes=[]), "routes"),
    ("no-routes-key", lambda r: r.pop("routes"), "routes"),
    ("seq-mismatch", lambda r: r.update(seq="05"), "annotations of sequence 05, not 04"),
    ("frame-beyond-sequence", _route(end_frame=5000), "beyond the 271 frames"),
    ("waypoint-frame-beyond", lambda r: (r["routes"][0]["waypoints"][-1].update(frame=400),
                                         r["routes"][0].update(end_frame=400)), "beyond the 271 frames"),
    ("waypoint-far-off", _wp(x=1e9, y=1e9), "from the drive"),
    ("waypoint-nan", _wp(x=float("nan")), "from the drive"),
    ("waypoint-outside-route", lambda r: _wp(frame=r["routes"][0]["end_frame"] + 1)(r), "outside the route"),
    ("waypoint-at-start", lambda r: _wp(frame=r["routes"][0]["start_frame"])(r), "outside the route"),
    ("end-before-start", lambda r: _route(end_frame=r["routes"][0]["start_frame"])(r), "not after start_frame"),
    ("unknown-token", _route(encoding=["XX"]), "unknown token"),
    ("negative-frame", _route(start_frame=-4), "start_frame"),
    ("extra-key", _route(colour="red"), "colour"),
    ("missing-instruction", lambda r: r["routes"][0].pop("instruction"), "instruction"),
]


@pytest.mark.parametrize("name,edit,frag", ANN_BAD, ids=[n for n, _, _ in ANN_BAD])
def test_bad_annotation_files(tmp_path, name, edit, frag):
    from kitti_lang.config import load_sequences
    from kitti_lang.data.kitti import read_calib, read_poses
    from kitti_lang.errors import ConfigError
    from kitti_lang.frames import cam2world_to_velo2world
    from kitti_lang.replay.annotations import check_against_drive, load_annotations
    from kitti_lang.config import bundled_kitti_dir

    p = _ann(tmp_path, edit)
    before = tree_md5(p)
    b = bundled_kitti_dir()
    xy = cam2world_to_velo2world(read_poses(b / "poses" / "04.txt"), read_calib(b / "sequences" / "04" / "calib.txt")["Tr"])[:, :2, 3]
    assert len(xy) == load_sequences().kitti["04"].frames
    with pytest.raises(ConfigError) as e:
        check_against_drive(load_annotations("04", p), p, xy)
    msg = str(e.value)
    assert str(p) in msg and frag in msg and "\n" not in msg
    assert ": :" not in msg and "Value error" not in msg, msg  # the validator's sentence, not pydantic's labels
    assert tree_md5(p) == before


@pytest.mark.parametrize("content", [b"\xff\xfe\x00binary\x00", b"\x89PNG\r\n\x1a\n", b"[1, 2, 3]\n", b"just text\n"])
def test_binary_or_non_mapping_annotation_files(tmp_path, content):
    from kitti_lang.errors import ConfigError
    from kitti_lang.replay.annotations import load_annotations

    p = tmp_path / "04.yaml"
    p.write_bytes(content)
    with pytest.raises(ConfigError) as e:
        load_annotations("04", p)
    assert str(p) in str(e.value) and "\n" not in str(e.value)
    assert p.read_bytes() == content


def test_the_shipped_annotations_pass_the_new_checks():
    from kitti_lang.config import bundled_kitti_dir
    from kitti_lang.data.kitti import read_calib, read_poses
    from kitti_lang.frames import cam2world_to_velo2world
    from kitti_lang.replay.annotations import annotations_dir, check_against_drive, load_annotations

    from kitti_lang.synth.build import twin_pose_source

    b = bundled_kitti_dir()
    files = sorted(annotations_dir().glob("*.yaml"))
    assert [f.stem for f in files] == [f"{i:02d}" for i in range(22)]
    for f in files:
        s = f.stem  # 00-10 on KITTI ground truth, 11-21 on the SemanticKITTI (SuMa) poses their twins follow
        poses = b / "poses" / f"{s}.txt" if twin_pose_source(s) == "gt" else b / "sequences" / s / "semantickitti_poses.txt"
        xy = cam2world_to_velo2world(read_poses(poses), read_calib(b / "sequences" / s / "calib.txt")["Tr"])
        check_against_drive(load_annotations(s), f, xy[:, :2, 3])


# ---- replay --------------------------------------------------------------------------------------------------
REPLAY_BAD = [
    (["--instruction", "turn left", "--route", "04-s01"], "--route"),
    (["--instruction", "turn left", "--all"], "--all"),
    (["--start-frame", "5"], "--start-frame"),
    (["--end-frame", "5"], "--end-frame"),
    (["--instruction", "turn left", "--start-frame", "10", "--end-frame", "5"], "--end-frame 5 must be after"),
    (["--instruction", "turn left", "--start-frame", "10", "--end-frame", "10"], "must be after"),
    (["--instruction", "turn left", "--start-frame", "-1", "--end-frame", "10"], "--start-frame -1"),
    (["--instruction", "turn left", "--start-frame", "0", "--end-frame", "-10"], "--end-frame -10"),
    (["--instruction", "turn left"], "needs --start-frame and --end-frame"),
    (["--instruction", "   ", "--start-frame", "0", "--end-frame", "10"], "--instruction is empty"),
    (["--instruction", "turn left " * 250, "--start-frame", "0", "--end-frame", "10"], "2,000"),
    (["--route", "04-s01", "--all"], "--all"),
    (["--rerun", "{tmp}/rec.txt"], "--rerun"),
    (["--rerun", "{tmp}"], "--rerun"),
    (["--out", "{file}"], "--out"),
    (["--out", "{file}/runs"], "--out"),
]


@pytest.mark.parametrize("args,frag", REPLAY_BAD, ids=[" ".join(a)[:40] for a, _ in REPLAY_BAD])
def test_replay_refuses_bad_options_before_work(capsys, tmp_path, a_file, args, frag):
    argv = [a.format(tmp=tmp_path, file=a_file) for a in args]
    code, out, err = run_cli(capsys, "replay", "--seq", "04", "--root", tmp_path / "nothing", *argv)
    assert_refused(code, out, err, frag)
    assert not (tmp_path / "nothing").exists()


@pytest.mark.parametrize("start,beyond", [(0, 10_000), (5, 0), (5, 1)])
def test_replay_end_frame_beyond_the_sequence(capsys, tmp_path, real_copy, start, beyond):
    from kitti_lang.data.kitti import KittiSequence

    end = KittiSequence(real_copy, "00").n_frames + beyond
    code, out, err = run_cli(capsys, "replay", "--seq", "00", "--root", real_copy, "--instruction",
                             "Turn right at the next junction.", "--start-frame", start, "--end-frame", end,
                             "--out", tmp_path / "runs")
    assert_refused(code, out, err, f"--end-frame {end}", "beyond")
    assert not any((tmp_path / "runs").glob("00-*"))


def _fake_annotations(root: Path, edit=None):
    from kitti_lang.data.kitti import KittiSequence
    from kitti_lang.replay.annotations import Annotations, Route, Waypoint

    xy = KittiSequence(root, "00").velo2world("gt")[:, :2, 3]

    def route(i, a, b):
        m = (a + b) // 2
        wps = [Waypoint(frame=m, x=xy[m, 0], y=xy[m, 1], token="L"), Waypoint(frame=b, x=xy[b, 0], y=xy[b, 1])]
        return Route(id=f"00-r{i:02d}", start_frame=a, end_frame=b, instruction="Take the first left.",
                     encoding=["L"], waypoints=wps, turns=1, length_m=10.0)

    return Annotations(seq="00", routes=[route(1, 0, 20), route(2, 30, 50), route(3, 60, 80)])


@pytest.mark.parametrize("case,frag", [("unknown-route", "no route '00-r99'"), ("far-waypoint", "from the drive"),
                                       ("beyond", "beyond the")])
def test_replay_bad_annotations_refused_before_loading(capsys, tmp_path, monkeypatch, real_copy, case, frag):
    import kitti_lang.mapdb as mapdb
    import kitti_lang.replay.run as run
    from kitti_lang.data.kitti import KittiSequence

    ann = _fake_annotations(real_copy)
    if case == "far-waypoint":
        ann.routes[1].waypoints[0].x = 1e9
    if case == "beyond":
        n = KittiSequence(real_copy, "00").n_frames
        ann.routes[2].end_frame = n + 3
        ann.routes[2].waypoints[-1].frame = n + 3
    monkeypatch.setattr(run, "load_annotations", lambda seq, path=None: ann)
    monkeypatch.setattr(mapdb.MapDB, "for_sequence", lambda *a, **k: pytest.fail("the map was loaded"))
    extra = ["--route", "00-r99"] if case == "unknown-route" else []
    code, out, err = run_cli(capsys, "replay", "--seq", "00", "--root", real_copy, *extra, "--out", tmp_path / "runs")
    assert_refused(code, out, err, frag)
    assert not any((tmp_path / "runs").glob("00-*"))


def test_latest_moves_only_for_complete_runs(tmp_path):
    from kitti_lang.replay.run import mark_latest, out_dir

    a = out_dir(str(tmp_path), "04")
    assert not (tmp_path / "latest").exists()  # a new run folder does not move latest
    mark_latest(a)
    assert os.readlink(tmp_path / "latest") == a.name
    b = out_dir(str(tmp_path), "04")
    assert os.readlink(tmp_path / "latest") == a.name and b != a
    mark_latest(b)
    assert os.readlink(tmp_path / "latest") == b.name
    assert not list(tmp_path.glob(".latest-*"))


def test_interrupted_replay_keeps_finished_routes(capsys, tmp_path, monkeypatch, real_copy):
    """Ctrl-C during a run: the finished routes and a summary marked partial are kept; latest stays put."""
    import kitti_lang.replay.run as run
    from kitti_lang.replay.loop import EpisodeResult

    ann = _fake_annotations(real_copy)
    monkeypatch.setattr(run, "load_annotations", lambda seq, path=None: ann)
    calls = []

    def episode(db, predictor, task, settings, **k):
        calls.append(task.route_id)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return EpisodeResult(task.route_id, task.instruction, task.tokens, True, "", 3, 12.0, 1, 1, 1, np.zeros((4, 3)))

    monkeypatch.setattr(run, "run_episode", episode)
    _no_map(monkeypatch)
    runs = tmp_path / "runs"
    runs.mkdir()
    (runs / "latest").symlink_to("previous-run")
    code, out, err = run_cli(capsys, "replay", "--seq", "00", "--root", real_copy, "--out", runs)
    assert code == 130 and "interrupted" in err and "Traceback" not in err, out + err
    assert "run partial: 1 of 3 routes" in out
    (d,) = [p for p in runs.iterdir() if p.name.startswith("00-")]
    summary = json.loads((d / "summary.json").read_text())
    assert summary["status"] == "partial (1 of 3 routes; interrupted)"
    assert [r["route"] for r in summary["results"]] == ["00-r01"]
    assert (d / "trajectory_00-r01.csv").is_file() and (d / "results.csv").is_file()
    assert os.readlink(runs / "latest") == "previous-run"
    assert not [p for p in d.iterdir() if ".tmp" in p.name]


def _no_map(monkeypatch):
    """The episodes are faked in these tests: no map database needs building."""
    import kitti_lang.mapdb as mapdb

    monkeypatch.setattr(mapdb.MapDB, "for_sequence", classmethod(lambda cls, *a, **k: object()))


def test_replay_interrupted_while_the_recording_starts_leaves_a_partial_summary(capsys, tmp_path, monkeypatch, real_copy):
    """Ctrl-C after the run folder exists but before a route ran (writing the map into the recording takes
    seconds): the folder holds a summary marked partial (0 routes), not nothing; latest stays put."""
    import kitti_lang.replay.run as run
    import kitti_lang.viz as viz

    ann = _fake_annotations(real_copy)
    monkeypatch.setattr(run, "load_annotations", lambda seq, path=None: ann)

    class Interrupted:
        def __init__(self, *a, **k):
            raise KeyboardInterrupt

    monkeypatch.setattr(viz, "RerunLogger", Interrupted)
    monkeypatch.setattr(run, "run_episode", lambda *a, **k: pytest.fail("a route ran"))
    _no_map(monkeypatch)
    runs = tmp_path / "runs"
    runs.mkdir()
    (runs / "latest").symlink_to("previous-run")
    code, out, err = run_cli(capsys, "replay", "--seq", "00", "--root", real_copy, "--out", runs,
                             "--rerun", tmp_path / "rec.rrd")
    assert code == 130 and "interrupted" in err and "Traceback" not in err, out + err
    (d,) = [p for p in runs.iterdir() if p.name.startswith("00-")]
    assert json.loads((d / "summary.json").read_text())["status"] == "partial (0 of 3 routes; interrupted)"
    assert os.readlink(runs / "latest") == "previous-run"


def test_failed_replay_is_marked_partial_and_complete_run_moves_latest(capsys, tmp_path, monkeypatch, real_copy):
    import kitti_lang.replay.run as run
    from kitti_lang.errors import KittiLangError
    from kitti_lang.replay.loop import EpisodeResult

    def failing(db, predictor, task, settings, **k):
        raise KittiLangError("planner exploded")

    monkeypatch.setattr(run, "run_episode", failing)
    _no_map(monkeypatch)
    runs = tmp_path / "runs"
    argv = ["replay", "--seq", "00", "--root", real_copy, "--instruction", "Turn right at the next junction.",
            "--start-frame", "0", "--end-frame", "40", "--out", runs]
    code, out, err = run_cli(capsys, *argv)
    assert_refused(code, out, err, "planner exploded")
    (d,) = [p for p in runs.iterdir() if p.name.startswith("00-")]
    assert json.loads((d / "summary.json").read_text())["status"].startswith("partial (0 of 1 routes; KittiLangError")
    assert not (runs / "latest").exists()

    def ok(db, predictor, task, settings, **k):
        return EpisodeResult(task.route_id, task.instruction, task.tokens, True, "", 3, 12.0, 1, 1, 1, np.zeros((4, 3)))

    monkeypatch.setattr(run, "run_episode", ok)
    code, out, err = run_cli(capsys, *argv)
    assert code == 0, err
    done = os.readlink(runs / "latest")
    assert json.loads((runs / done / "summary.json").read_text())["status"] == "complete"


# ---- bev -------------------------------------------------------------------------------------------------------
BEV_BAD = [
    (["--png", "{tmp}/x.xyz"], ["--png", "ending in .png"]),
    (["--png", "{tmp}"], ["--png", "is a folder"]),
    (["--png", "{tmp}/"], ["--png", "is a folder"]),
    (["--png", "{file}/b.png"], ["--png", "a-file.txt"]),
    (["--npy", "{tmp}/x.txt"], ["--npy", ".npy"]),
    (["--npy", "{tmp}"], ["--npy", "is a folder"]),
    (["--dx", "nan"], ["--dx"]),
    (["--dy", "inf"], ["--dy"]),
    (["--yaw-offset", "nan"], ["--yaw-offset"]),
    (["--resolution", "0"], ["--resolution"]),
    (["--resolution", "-0.25"], ["--resolution"]),
    (["--size", "4"], ["--size 4"]),
    (["--cache-dir", "{file}"], ["--cache-dir", "a-file.txt"]),
    (["--cache-dir", "{file}/db"], ["--cache-dir", "a-file.txt"]),
]


@pytest.mark.parametrize("args,frags", BEV_BAD, ids=[" ".join(a) for a, _ in BEV_BAD])
def test_bev_refuses_bad_options_before_work(capsys, tmp_path, a_file, args, frags, monkeypatch):
    import kitti_lang.sources as sources

    monkeypatch.setattr(sources, "open_sequence", lambda *a, **k: pytest.fail("work started"))
    argv = [a.format(tmp=tmp_path, file=a_file) for a in args]
    code, out, err = run_cli(capsys, "bev", "--seq", "00", "--frame", "0", *argv)
    assert_refused(code, out, err, *frags)
    assert a_file.read_text() == "a file, not a folder\n"


@pytest.mark.parametrize("args,frag", [(["--dx", "1e12"], "outside the map"), (["--dy", "-1e9"], "outside the map"),
                                       (["--dx", "500"], "outside the map"), (["--frame", "99999"], "frame 99999"),
                                       (["--frame", "-1"], "frame -1")])
def test_bev_refuses_poses_off_the_map(capsys, tmp_path, real_root, args, frag):
    argv = ["--frame", "0", *args] if "--frame" not in args else args
    code, out, err = run_cli(capsys, "bev", "--seq", "00", "--root", real_root, *argv, "--png", tmp_path / "b.png")
    assert_refused(code, out, err, frag)
    assert not (tmp_path / "b.png").exists()


# ---- other commands' output paths ----------------------------------------------------------------------------
OUT_BAD = [
    (["train", "nle", "--out", "{file}"], "--out"),
    (["train", "nle", "--out", "{file}/ckpt"], "--out"),
    (["train", "wgn", "--out", "{file}"], "--out"),
    (["train", "wgn", "--out", "{file}/ckpt"], "--out"),
    (["wgn", "eval", "--out", "{tmp}"], "--out"),
    (["wgn", "eval", "--out", "{file}/e.json"], "--out"),
    (["wgn", "eval", "--report", "{tmp}"], "--report"),
    (["wgn", "report", "{file}", "--out", "{tmp}"], "--out"),
    (["wgn", "report", "{file}", "--out", "{tmp}/w.md"], "a-file.txt"),
    (["nle-eval", "--record", "--checkpoint", "{tmp}/missing"], "missing"),
    (["poses", "--seq", "00", "--out", "{tmp}"], "--out"),
    (["poses", "--seq", "00", "--out", "{file}/p.txt"], "--out"),
    (["annotate", "--seq", "04", "--out", "{tmp}"], "--out"),
    (["annotate", "--seq", "04", "--out", "{tmp}/a.txt"], "--out"),
    (["annotate", "--seq", "04", "--out", "{file}/a.yaml"], "--out"),
    (["build-db", "--seq", "00", "--cache-dir", "{file}"], "--cache-dir"),
]


@pytest.mark.parametrize("argv,frag", OUT_BAD, ids=[" ".join(a[:3]) + f"-{i}" for i, (a, _) in enumerate(OUT_BAD)])
def test_output_paths_checked_before_work(capsys, tmp_path, a_file, monkeypatch, argv, frag):
    import kitti_lang.sources as sources

    monkeypatch.setattr(sources, "open_sequence", lambda *a, **k: pytest.fail("work started"))
    code, out, err = run_cli(capsys, *[a.format(tmp=tmp_path, file=a_file) for a in argv])
    assert_refused(code, out, err, frag)
    assert a_file.read_text() == "a file, not a folder\n"
    assert not list(tmp_path.rglob("*.tmp"))


@pytest.mark.parametrize("cmd,name", [(["train", "wgn"], "notes.md"), (["train", "wgn"], "config.json"),
                                      (["train", "nle"], "config.json")])
def test_training_refuses_to_overwrite_a_folder_it_did_not_write(capsys, tmp_path, monkeypatch, cmd, name):
    import kitti_lang.waypoint.pipeline as pipeline

    monkeypatch.setattr(pipeline, "train", lambda *a, **k: pytest.fail("training started"))
    d = tmp_path / "mine"
    d.mkdir()
    (d / name).write_text("my own file\n")
    code, out, err = run_cli(capsys, *cmd, "--out", d, *(["--max-steps", "1", "--no-eval"] if cmd[1] == "nle" else []))
    assert_refused(code, out, err, "--out", str(d))
    assert (d / name).read_text() == "my own file\n" and len(list(d.iterdir())) == 1


CONFIG_BAD = [
    (["train", "nle", "--config", "{bin}"], "not a UTF-8 text file"),
    (["train", "wgn", "--config", "{bin}"], "not a UTF-8 text file"),
    (["encode", "--file", "{bin}"], "UTF-8"),
    (["encode", "turn left " * 300], "2,000"),
    (["encode", "--file", "{long}"], "line 1 of"),
    (["encode"], "no instruction given"),
    (["encode", "--engine", "magic", "turn left"], "--engine"),
]


@pytest.mark.parametrize("argv,frag", CONFIG_BAD, ids=[f"{a[0]}-{i}" for i, (a, _) in enumerate(CONFIG_BAD)])
def test_binary_and_absurd_inputs(capsys, tmp_path, argv, frag):
    binf = tmp_path / "config.yaml"
    binf.write_bytes(b"\xff\xd8\xff\xe0\x00\x10JFIF\x00\x01\xfe\xff")
    longf = tmp_path / "long.txt"
    longf.write_text("take the second left " * 5000 + "\n")
    before = tree_md5(tmp_path)
    code, out, err = run_cli(capsys, *[a.format(bin=binf, long=longf) for a in argv])
    assert_refused(code, out, err, frag)
    assert tree_md5(tmp_path) == before


# ---- reports ----------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("n", [1, 4, 10, 14, 33, 50, 122, 250, 399])
def test_sweep_plot_with_a_100_percent_cell(tmp_path, n):
    import pandas as pd

    from kitti_lang.eval.report import sweep_plot
    from kitti_lang.eval.stats import wilson_interval

    rows = []
    for model in ("cnn-d", "ed"):
        for angle, k in ((0, n), (30, n // 2)):
            lo, hi = wilson_interval(k, n)
            rows.append({"model": model, "angle": angle, "n": n, "correct": k, "acc": 100 * k / n,
                         "lo": 100 * lo, "hi": 100 * hi})
    p = tmp_path / "table6.png"
    sweep_plot(pd.DataFrame(rows), p)
    assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_wilson_upper_bound_below_one_is_why_yerr_is_clipped():
    from kitti_lang.eval.stats import wilson_interval

    below = [n for n in range(1, 400) if wilson_interval(n, n)[1] < 1.0]
    assert below  # the rounding that used to crash matplotlib exists; the plot clips it


def test_atomic_writes_leave_no_stray_files(tmp_path):
    from kitti_lang.safeio import atomic_path, atomic_write_text

    p = atomic_write_text(tmp_path / "a.json", "{}\n")
    assert p.read_text() == "{}\n" and oct(p.stat().st_mode & 0o777) == oct(0o666 & ~_umask())
    with pytest.raises(RuntimeError):
        with atomic_path(tmp_path / "a.json") as tmp:
            tmp.write_text("half")
            raise RuntimeError("boom")
    assert p.read_text() == "{}\n"
    assert sorted(x.name for x in tmp_path.iterdir()) == ["a.json"]


def _umask() -> int:
    m = os.umask(0)
    os.umask(m)
    return m


def test_unexpected_errors_are_one_line(capsys, monkeypatch):
    """The last line of defence: a bug still ends in one line (and the traceback with KITTI_LANG_DEBUG=1)."""
    import kitti_lang.cachetool as ct

    monkeypatch.setattr(ct, "scan_cache", lambda *a, **k: (_ for _ in ()).throw(ZeroDivisionError("boom")))
    code, out, err = run_cli(capsys, "cache")
    assert code == 1 and "Traceback" not in err and "unexpected ZeroDivisionError: boom" in err
    monkeypatch.setenv("KITTI_LANG_DEBUG", "1")
    with pytest.raises(ZeroDivisionError):
        main(["cache"])
