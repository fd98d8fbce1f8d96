"""Provenance: the recorded revision says when a result came from uncommitted code."""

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
