"""Which route annotations a command reads: --annotations FILE_OR_DIR > $KITTI_LANG_ANNOTATIONS > packaged;
and which sequences.yaml: $KITTI_LANG_SEQUENCES > packaged (in a checkout, links to the top-level sources)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from kitti_lang import config
from kitti_lang.errors import ConfigError
from kitti_lang.replay.annotations import ANNOTATIONS_ENV, annotations_dir, load_annotations, resolve_annotations

REPO = Path(__file__).resolve().parents[1]


def _copy(folder: Path, seq: str = "03", as_name: str | None = None) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    return Path(shutil.copy(REPO / "annotations" / f"{seq}.yaml", folder / (as_name or f"{seq}.yaml")))


def test_packaged_annotations_are_the_top_level_sources_in_a_checkout(monkeypatch):
    monkeypatch.delenv(ANNOTATIONS_ENV, raising=False)
    assert annotations_dir().resolve() == (REPO / "annotations").resolve()
    ref = resolve_annotations("03")
    assert ref.origin == "packaged" and ref.path == (REPO / "annotations" / "03.yaml").resolve()
    d = ref.as_dict()
    assert d["path"] == str(ref.path) and len(d["sha256"]) == 16


def test_option_beats_environment_beats_packaged(tmp_path, monkeypatch):
    env_dir, opt_dir = tmp_path / "env", tmp_path / "opt"
    _copy(env_dir)
    _copy(opt_dir)
    monkeypatch.setenv(ANNOTATIONS_ENV, str(env_dir))
    assert resolve_annotations("03").path == (env_dir / "03.yaml").resolve()
    assert resolve_annotations("03").origin == f"${ANNOTATIONS_ENV}"
    ref = resolve_annotations("03", opt_dir)
    assert ref.path == (opt_dir / "03.yaml").resolve() and ref.origin == "--annotations"
    assert load_annotations("03", opt_dir).seq == "03"


def test_a_file_is_used_as_it_is_whatever_its_name(tmp_path, monkeypatch):
    monkeypatch.delenv(ANNOTATIONS_ENV, raising=False)
    f = _copy(tmp_path, as_name="my-routes.yaml")
    assert resolve_annotations("03", f).path == f.resolve()
    assert [r.id for r in load_annotations("03", f).routes] == [r.id for r in load_annotations("03").routes]


def test_annotations_of_another_sequence_are_refused(tmp_path):
    f = _copy(tmp_path, seq="00", as_name="03.yaml")
    with pytest.raises(ConfigError) as e:
        load_annotations("03", tmp_path)
    msg = str(e.value)
    assert str(f.resolve()) in msg and "sequence 00, not 03" in msg and "\n" not in msg


def test_a_folder_without_the_sequence_names_where_it_came_from(tmp_path, monkeypatch):
    _copy(tmp_path, seq="00")
    monkeypatch.setenv(ANNOTATIONS_ENV, str(tmp_path))
    with pytest.raises(ConfigError) as e:
        load_annotations("03")
    msg = str(e.value)
    assert str(tmp_path.resolve() / "03.yaml") in msg and f"${ANNOTATIONS_ENV}" in msg
    assert "kitti-lang annotate --seq 03" in msg


def test_sequences_yaml_environment_then_packaged(tmp_path, monkeypatch):
    monkeypatch.delenv(config.SEQUENCES_ENV, raising=False)
    packaged = config.sequences_path()
    assert packaged.parent.name == "resources" and packaged.resolve() == (REPO / "sequences.yaml").resolve()
    own = Path(shutil.copy(REPO / "sequences.yaml", tmp_path / "mine.yaml"))
    monkeypatch.setenv(config.SEQUENCES_ENV, str(own))
    assert config.sequences_path() == own and config.load_sequences().kitti["03"].role == "test"


def test_version_option_prints_the_installed_version(capsys):
    from importlib.metadata import version

    from kitti_lang.cli import main

    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0
    assert capsys.readouterr().out.strip() == f"kitti-lang {version('kitti-lang')}"


def test_sweep_checks_the_annotations_it_was_given(tmp_path, monkeypatch):
    """sweep --annotations: the file the jobs will read is the one checked against the drive before any work
    (not the packaged one), and the refusal names it."""
    import yaml

    import kitti_lang.sources as sources
    from kitti_lang.config import bundled_kitti_dir
    from kitti_lang.data.kitti import read_calib, read_poses
    from kitti_lang.eval.sweep import SweepSettings, prepare
    from kitti_lang.frames import cam2world_to_velo2world

    b = bundled_kitti_dir()
    v2w = cam2world_to_velo2world(read_poses(b / "poses" / "04.txt"), read_calib(b / "sequences" / "04" / "calib.txt")["Tr"])

    class Drive:  # the drive of 04 without building its twin
        seq = "04"

        def velo2world(self, which):
            assert which == "gt"
            return v2w

    monkeypatch.setattr(sources, "open_sequence", lambda seq, root=None, progress=None: (Drive(), None))
    mine = _copy(tmp_path / "mine", "04")
    raw = yaml.safe_load(mine.read_text())
    raw["routes"][0]["waypoints"][0]["x"] = 1e9
    mine.write_text(yaml.safe_dump(raw, sort_keys=False))
    with pytest.raises(ConfigError) as e:
        prepare(SweepSettings(seqs=["04"], models=["cnn-d"]), None, annotations=str(tmp_path / "mine"))
    msg = str(e.value)
    assert str(mine.resolve()) in msg and "from the drive" in msg, msg
