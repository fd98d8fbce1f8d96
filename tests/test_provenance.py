"""Provenance: the recorded revision says when a result came from uncommitted code."""

import pytest

from kitti_lang import provenance


def test_git_commit_marks_uncommitted_changes(monkeypatch):
    calls = []

    def fake_git(*args):
        calls.append(args)
        if args[0] == "rev-parse":
            return "abc1234"
        return " M kitti_lang/replay/loop.py"

    monkeypatch.setattr(provenance, "_git", fake_git)
    assert provenance.git_commit() == "abc1234+dirty"
    status = [c for c in calls if c[0] == "status"][0]
    assert ":/kitti_lang" in status and ":/annotations" in status  # code and routes, not the reports it writes


def test_git_commit_clean_and_outside_a_checkout(monkeypatch):
    monkeypatch.setattr(provenance, "_git", lambda *a: "abc1234" if a[0] == "rev-parse" else "")
    assert provenance.git_commit() == "abc1234"
    monkeypatch.setattr(provenance, "_git", lambda *a: None)
    assert provenance.git_commit() is None


def test_versions_names_the_libraries_that_shape_results():
    v = provenance.versions()
    assert {"python", "kitti-lang", "numpy", "torch"} <= set(v)


def test_no_commit_for_a_package_outside_a_kitti_lang_checkout(tmp_path, monkeypatch):
    """An installed package (site-packages, a --target folder) inside some other git repository must not
    report that repository's commit: git is not even asked."""
    checkout = tmp_path / "kitti-lang"
    (checkout / ".git").mkdir(parents=True)
    (checkout / "pyproject.toml").write_text("")
    monkeypatch.setattr(provenance, "__file__", str(checkout / "kitti_lang" / "provenance.py"))
    assert provenance.source_checkout() == checkout.resolve()
    other = tmp_path / "someone-elses-repo"
    (other / ".git").mkdir(parents=True)
    monkeypatch.setattr(provenance, "__file__", str(other / "site" / "kitti_lang" / "provenance.py"))
    monkeypatch.setattr(provenance.subprocess, "run", lambda *a, **k: pytest.fail("git was asked"))
    assert provenance.source_checkout() is None and provenance.git_commit() is None
