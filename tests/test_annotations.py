"""Route annotations: the committed files validate, bad files get one clear error, and the generator makes
consistent routes from a twin's road graph."""

from __future__ import annotations

import pytest
import yaml

from kitti_lang.errors import ConfigError
from kitti_lang.eval.parallel import run_jobs
from kitti_lang.eval.stats import pct_ci, wilson_interval
from kitti_lang.replay.annotations import annotations_dir, load_annotations

SEQS = [f"{i:02d}" for i in range(11)]


@pytest.mark.parametrize("seq", SEQS)
def test_committed_annotations_validate(seq):
    ann = load_annotations(seq)
    assert ann.seq == seq and ann.routes
    for r in ann.routes:
        assert 0 <= r.start_frame < r.end_frame
        frames = [w.frame for w in r.waypoints]
        assert frames == sorted(frames) and r.start_frame < frames[0] and frames[-1] == r.end_frame
        assert r.turns == sum(t in ("L", "R", "TL", "TR") for t in r.encoding)


def test_long_sequences_have_several_routes_with_turns():
    for seq in ("00", "02", "05", "08"):
        ann = load_annotations(seq)
        assert len(ann.routes) >= 4
        assert {r.turns for r in ann.routes} & {1, 2, 3}


def test_rule_parser_reads_every_annotated_instruction():
    from kitti_lang.language.encode import NaturalLanguageEncoder

    enc = NaturalLanguageEncoder.load(engine="rules")
    for seq in SEQS:
        for r in load_annotations(seq).routes:
            assert list(enc.encode(r.instruction)) == r.encoding, (seq, r.id, r.instruction)


def _write(tmp_path, mutate):
    raw = yaml.safe_load((annotations_dir() / "00.yaml").read_text())
    mutate(raw)
    p = tmp_path / "00.yaml"
    p.write_text(yaml.safe_dump(raw))
    return p


@pytest.mark.parametrize("mutate, fragment", [
    (lambda d: d["routes"][0].update(colour="red"), "routes.0.colour"),
    (lambda d: d["routes"][0].update(encoding=["L", "XX"]), "unknown token"),
    (lambda d: d["routes"][0].update(end_frame=0), "is not after start_frame"),
    (lambda d: d["routes"][0]["waypoints"][-1].update(token="L"), "destination"),
    (lambda d: d["routes"][0].update(encoding=list(reversed(d["routes"][0]["encoding"])) + ["L"]), "differ from the encoding"),
])
def test_bad_annotations_get_one_clear_error(tmp_path, mutate, fragment):
    with pytest.raises(ConfigError) as e:
        load_annotations("00", _write(tmp_path, mutate))
    assert "00.yaml" in str(e.value) and fragment in str(e.value) and "\n" not in str(e.value)


def test_missing_annotations_say_how_to_make_them(tmp_path):
    with pytest.raises(ConfigError, match="kitti-lang annotate --seq 42"):
        load_annotations("42", tmp_path / "42.yaml")


def _square(x):
    return x * x


def test_jobs_return_in_order_for_any_worker_count():
    jobs = list(range(12))
    assert run_jobs(_square, jobs, n_jobs=1) == run_jobs(_square, jobs, n_jobs=2) == [j * j for j in jobs]


def test_wilson_interval():
    lo, hi = wilson_interval(19, 20)
    assert 0.75 < lo < 0.95 < hi <= 1.0
    assert pct_ci(0, 0) == "n/a"
