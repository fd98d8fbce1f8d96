"""Installed like any Python package: the sdist builds from the source tree, the wheel builds from the sdist,
and the wheel installed into a bare folder runs the README's commands from an empty folder, without the
checkout on the path, with the same results as the checkout (``replay --seq 03``'s results.csv).

The build runs offline (no build isolation) with the setuptools that ``.[test]`` installs; the build works on
a copy of the source tree so that it leaves no build/ or egg-info folders in the checkout. The commands share
the test session's cache (fresh in CI), so the twin of 03 is built once, by the checkout's replay.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tarfile
import tomllib
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((REPO / "pyproject.toml").read_text())
VERSION = PYPROJECT["project"]["version"]
IGNORED = shutil.ignore_patterns(".git", ".venv", "outputs", "build", "dist", "*.egg-info", "__pycache__", ".*_cache",
                                 ".pytest_cache", ".cache", "*.rrd")

pytestmark = pytest.mark.slow


def _env(pythonpath: Path, empty_root: Path) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith("KITTI_LANG_") or k == "KITTI_LANG_CACHE"}
    env.update(PYTHONPATH=str(pythonpath), KITTI_ROOT=str(empty_root), PYTHONDONTWRITEBYTECODE="1")
    return env


def _run(cmd: list[str], cwd: Path, env: dict | None = None, timeout: int = 300) -> str:
    r = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    out = r.stdout + r.stderr
    assert r.returncode == 0, f"{' '.join(map(str, cmd))} failed ({r.returncode}):\n{out[-3000:]}"
    return out


def _build(backend_hook: str, src: Path, dist: Path) -> tuple[Path, str]:
    """Call the PEP 517 hook of [build-system] (setuptools.build_meta) in a fresh interpreter, every warning shown."""
    code = (f"import sys; from {PYPROJECT['build-system']['build-backend']} import {backend_hook}; "
            f"print('BUILT', {backend_hook}(sys.argv[1]))")
    out = _run([sys.executable, "-W", "always", "-c", code, str(dist)], cwd=src,
               env={**os.environ, "PYTHONPATH": ""})
    name = [line.split()[1] for line in out.splitlines() if line.startswith("BUILT ")][-1]
    return dist / name, out


def _check_backend_version() -> None:
    """The setuptools in this environment is one that [build-system] asks for (the build is not isolated)."""
    from importlib.metadata import version

    from packaging.requirements import Requirement

    for spec in PYPROJECT["build-system"]["requires"]:
        req = Requirement(spec)
        assert req.specifier.contains(version(req.name)), (
            f"{req.name} {version(req.name)} does not satisfy build-system requires {spec}: pip install -e '.[test]'")


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(site folder with the installed wheel, environment to run it, the checkout's replay folder)."""
    base = tmp_path_factory.mktemp("install")
    empty_root = base / "no-kitti"
    empty_root.mkdir()
    # the checkout's replay of 03 runs (and builds the twin into the cache) while the package builds
    ref_dir = base / "checkout-run"
    ref_dir.mkdir()
    ref = subprocess.Popen([sys.executable, "-m", "kitti_lang", "replay", "--seq", "03", "--out", str(ref_dir / "out")],
                           cwd=ref_dir, env=_env(REPO, empty_root), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True)
    try:
        _check_backend_version()
        src = base / "src"
        shutil.copytree(REPO, src, symlinks=True, ignore=IGNORED)
        dist = base / "dist"
        dist.mkdir()
        sdist, log_s = _build("build_sdist", src, dist)
        unpacked = base / "unpacked"
        with tarfile.open(sdist) as tf:
            tf.extractall(unpacked, **({"filter": "data"} if hasattr(tarfile, "data_filter") else {}))
        wheel, log_w = _build("build_wheel", unpacked / sdist.name.removesuffix(".tar.gz"), dist)
        site = base / "site"
        _run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-index", "--no-compile", "--quiet",
              "--target", str(site), str(wheel)], cwd=base)
        out, _ = ref.communicate(timeout=600)
    finally:
        if ref.poll() is None:
            ref.kill()
    assert ref.returncode == 0, f"replay --seq 03 in the checkout failed:\n{out[-3000:]}"
    return {"sdist": sdist, "wheel": wheel, "build_log": log_s + log_w, "site": site,
            "env": _env(site, empty_root), "ref": ref_dir / "out" / "latest", "base": base}


def test_the_build_backend_warns_about_nothing_deprecated(installed):
    log = installed["build_log"]
    assert "deprecat" not in log.lower(), log[-3000:]
    assert installed["sdist"].name == f"kitti_lang-{VERSION}.tar.gz"
    assert installed["wheel"].name == f"kitti_lang-{VERSION}-py3-none-any.whl"


def test_sdist_and_wheel_carry_annotations_config_and_licences(installed):
    top = (REPO / "annotations")
    want = sorted(p.name for p in top.glob("*.yaml"))
    assert want == [f"{i:02d}.yaml" for i in range(22)]  # 00-21
    with tarfile.open(installed["sdist"]) as tf:
        members = {m.name: m for m in tf.getmembers()}
        pre = f"kitti_lang-{VERSION}/"
        for name in want:  # regular files (the link in the checkout is resolved at build time)
            m = members[pre + "kitti_lang/resources/annotations/" + name]
            assert m.isfile() and tf.extractfile(m).read() == (top / name).read_bytes()
        for name in ("LICENSE", "NOTICE", "pyproject.toml", "kitti_lang/resources/sequences.yaml"):
            assert members[pre + name].isfile(), name
    with zipfile.ZipFile(installed["wheel"]) as zf:
        names = set(zf.namelist())
        for name in want:
            assert zf.read("kitti_lang/resources/annotations/" + name) == (top / name).read_bytes()
        assert zf.read("kitti_lang/resources/sequences.yaml") == (REPO / "sequences.yaml").read_bytes()
        assert "kitti_lang/resources/models/wgn/cnn-d/model.pt" in names
        info = f"kitti_lang-{VERSION}.dist-info/"
        assert {info + "licenses/LICENSE", info + "licenses/NOTICE"} <= names
        meta = zf.read(info + "METADATA").decode()
    assert f"License-Expression: {PYPROJECT['project']['license']}" in meta and f"Version: {VERSION}\n" in meta
    assert not any(n.startswith(("annotations/", "tests/")) or n == "sequences.yaml" for n in names)


def test_installed_package_reads_only_its_own_files(installed, tmp_path):
    site, env = installed["site"], installed["env"]
    code = ("import json, kitti_lang; from kitti_lang import config, provenance; "
            "from kitti_lang.replay.annotations import annotations_dir, resolve_annotations; "
            "print(json.dumps({'file': kitti_lang.__file__, 'version': kitti_lang.__version__, "
            "'annotations': str(annotations_dir()), 'ann03': str(resolve_annotations('03').path), "
            "'sequences': str(config.sequences_path()), 'git': provenance.git_commit()}))")
    got = json.loads(_run([sys.executable, "-c", code], cwd=tmp_path, env=env).strip().splitlines()[-1])
    for key in ("file", "annotations", "ann03", "sequences"):
        assert Path(got[key]).resolve().is_relative_to(site.resolve()), (key, got[key])
    assert got["version"] == VERSION and got["git"] is None
    out = _run([str(site / "bin" / "kitti-lang"), "--version"], cwd=tmp_path, env=env)
    assert out.strip() == f"kitti-lang {VERSION}"


def test_installed_commands_give_the_checkouts_results(installed, tmp_path):
    site, env, kl = installed["site"], installed["env"], [str(installed["site"] / "bin" / "kitti-lang")]
    out = _run(kl + ["replay", "--seq", "03"], cwd=tmp_path, env=env)
    assert "annotations of 03:" in out and "(packaged)" in out
    run = tmp_path / "outputs" / "replay" / "latest"
    assert (run / "results.csv").read_bytes() == (installed["ref"] / "results.csv").read_bytes()
    summary = json.loads((run / "summary.json").read_text())
    assert Path(summary["annotations"]["path"]).is_relative_to(site.resolve())
    assert summary["annotations"]["origin"] == "packaged" and summary["git"] is None
    assert summary["versions"]["kitti-lang"] == VERSION
    ref_summary = json.loads((installed["ref"] / "summary.json").read_text())
    assert ref_summary["annotations"]["sha256"] == summary["annotations"]["sha256"]

    out = _run(kl + ["encode", "take the second right and then a left at the traffic light"], cwd=tmp_path, env=env)
    assert "NR R TL" in out

    mine = tmp_path / "my-annotations"  # the user's own annotations, named in the report
    mine.mkdir()
    shutil.copy(REPO / "annotations" / "03.yaml", mine / "03.yaml")
    out = _run(kl + ["sweep", "--seqs", "03", "--models", "cnn-d", "--angles", "0", "--annotations", str(mine)],
               cwd=tmp_path, env=env)
    assert "cnn-d" in out and "0°" in out
    page = (tmp_path / "reports" / "table6.md").read_text()
    assert f"route annotations: 03@kitti: {(mine / '03.yaml').resolve()} (--annotations" in page  # twins: kitti by default
    assert (tmp_path / "reports" / "table6.csv").stat().st_size > 0 and (tmp_path / "reports" / "table6.png").is_file()
