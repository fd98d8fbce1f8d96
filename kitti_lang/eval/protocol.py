"""What a report page measures, in words a reader sees at the top of the page and under each table (issue 14).

Every page under ``reports/`` starts with :func:`page_header`: the kind of data (synthetic twin of KITTI NN,
procedural town, real KITTI), the realism profile of the synthetic worlds, the role of each world in the
evaluation protocol (sequences.yaml), which worlds the shipped networks saw in training, fine-tuning and
selection (read from the checkpoints' config.json and selection.json), and the commit the page ran at.
:func:`caption` gives the same facts in one line for a table.
"""

from __future__ import annotations

import json
from pathlib import Path

PROFILE_WORDS = {"clean": "clean (the generator's default worlds: uniform streets and scenery, far cleaner than "
                          "KITTI's; issue 13 measures the gap)",
                 "kitti": "kitti (KITTI-like: per-sequence street profiles, parked cars, facades, street trees, "
                          "sensor effects and label noise calibrated against real scans of 00)",
                 "kitti-random": "kitti-random (KITTI-like with its parameters drawn per world)"}


def profile_words(profile: str) -> str:
    """What a profile means, in words; ``'clean, kitti'`` (a page with rows of both) names each."""
    names = [p.strip() for p in profile.split(",") if p.strip()]
    if len(names) > 1:
        return "rows of each of " + ", ".join(f"**{p}**" for p in names) + " (named in every table): " + "; ".join(
            PROFILE_WORDS.get(p, p) for p in names)
    return PROFILE_WORDS.get(profile, profile)


def active_profile() -> str:
    """The realism profile the synthetic worlds are built with now (``clean`` where the tree has no profiles)."""
    try:
        from kitti_lang.synth.profiles import resolve_profile_name
    except ImportError:
        return "clean"
    return resolve_profile_name()


DEFAULT_PROFILE = None  # None: active_profile() at the time the page is written

MODEL_NAMES = {"cnn-d": "CNN-D", "ed": "Baseline 2 (ED)", "ed-nosem": "Baseline 1 (ED, no semantics)"}


def world_kind(name: str, source_kind: str | None = None) -> str:
    """'synthetic twin of KITTI 00', 'procedural town town2', 'real KITTI 00'."""
    from kitti_lang.config import load_sequences

    from kitti_lang.config import split_world

    if source_kind == "kitti":
        return f"real KITTI {name}"
    if split_world(name)[0] in load_sequences().kitti:
        return f"synthetic twin of KITTI {name}"
    return f"procedural town {name}"


def world_label(name: str, source_kind: str | None = None, short: bool = False) -> str:
    from kitti_lang.config import world_role

    role = world_role(name)
    if short:
        return f"{name} ({role})"
    return f"{world_kind(name, source_kind)} ({role})"


def _group(names: list[str]) -> str:
    """'twins of KITTI 00, 01 (test); towns town1-seed7 (validation)': worlds grouped by kind and role."""
    from kitti_lang.config import load_sequences, world_role

    from kitti_lang.config import split_world

    kitti = load_sequences().kitti
    groups: dict[tuple[str, str], list[str]] = {}
    for n in names:
        groups.setdefault(("twins of KITTI" if split_world(n)[0] in kitti else "towns", world_role(n)), []).append(n)
    return "; ".join(f"{k} {', '.join(v)} ({role})" for (k, role), v in groups.items())


def shipped_provenance(models=("cnn-d", "ed", "ed-nosem")) -> dict[str, dict]:
    """Per shipped model: base training worlds, fine-tuning worlds, selection worlds (selection.json next to the
    checkpoint; 'not recorded' where none), from the files in the package (or $KITTI_LANG_WGN_DIR)."""
    out = {}
    for m in models:
        try:
            d = _checkpoint_dir(m)
        except Exception:  # noqa: BLE001 - a page about one model must not fail on another's absence
            continue
        cfg = json.loads((d / "config.json").read_text())
        s = cfg.get("settings", cfg)
        base = list(s.get("data", {}).get("worlds", []))
        ft = list((s.get("finetune") or {}).get("worlds", []))
        sel_p = d / "selection.json"
        sel = json.loads(sel_p.read_text()) if sel_p.is_file() else None
        out[m] = {"train": base, "finetune": ft, "selection": sel}
    return out


def _checkpoint_dir(model: str) -> Path:
    from kitti_lang.waypoint.checkpoint import default_dir

    return Path(default_dir(model))


def seen_lines(models=("cnn-d", "ed", "ed-nosem")) -> list[str]:
    lines = []
    for m, p in shipped_provenance(models).items():
        sel = p["selection"]
        if sel is None:
            sel_txt = "selection not recorded"
        elif sel.get("worlds") and sel.get("protocol_ok") is False and sel.get("previous"):
            sel_txt = (f"re-selected on {_group(sel['worlds'])}, but first chosen on "
                       f"{_group(sel['previous'].get('worlds', []))} (**test worlds: these test numbers are not clean "
                       "test numbers**)")
        elif sel.get("worlds"):
            sel_txt = f"selected on {_group(sel['worlds'])}"
            if sel.get("protocol_ok") is False:
                sel_txt += " (**test worlds: these test numbers are not clean test numbers**)"
        else:
            sel_txt = "no selection (one candidate, fixed epochs)"
        lines.append(f"{MODEL_NAMES.get(m, m)}: trained on {_group(p['train']) or '?'}; fine-tuned on "
                     f"{_group(p['finetune']) if p['finetune'] else 'nothing'}; {sel_txt}")
    return lines


def page_header(worlds: list[str], what: str, commit: str | None = None, profile: str | None = DEFAULT_PROFILE,
                source_kinds: dict[str, str] | None = None, models=("cnn-d", "ed", "ed-nosem"),
                paper: str | None = None) -> list[str]:
    """Markdown lines (a block quote) for the top of a report page."""
    from kitti_lang.provenance import git_commit

    kinds = source_kinds or {}
    real = [w for w in worlds if kinds.get(w) == "kitti"]
    data = "real KITTI scans" if real and len(real) == len(worlds) else (
        "synthetic worlds generated by this code base" + (" and real KITTI" if real else ""))
    what = what[:1].upper() + what[1:]
    profile = profile or active_profile()
    lines = [f"> **What this page measures.** {what}.", ">",
             f"> - **Data:** {data}: {_group(worlds)}." + ("" if real else " No real KITTI scan is involved."),
             f"> - **Realism profile:** {profile_words(profile)}.",
             "> - **Protocol** (sequences.yaml): train = towns, fine-tune = twins of 05-07, validation = twins of 04, "
             "08, 09, 10 and the towns of seeds 7, 11, 23 (every selection and tuning), test = twins of 00-03, town2 "
             "and the towns of seeds 31, 42 (reported once, never used to choose)."]
    lines += [f"> - **Seen by the shipped networks:** {s}." for s in seen_lines(models)]
    if paper:
        lines.append(f"> - **Paper column:** {paper}; not the same data, so not a like-for-like comparison.")
    lines.append(f"> - **Commit:** `{commit or git_commit() or 'unknown'}`.")
    return lines


def caption(worlds: list[str], profile: str | None = DEFAULT_PROFILE, paper: str | None = None,
            source_kinds: dict[str, str] | None = None) -> str:
    """One line under a table: data kind, profile, roles, and what the paper column is."""
    kinds = source_kinds or {}
    profile = profile or active_profile()
    real = all(kinds.get(w) == "kitti" for w in worlds) and worlds
    txt = f"_Data: {'real KITTI' if real else 'synthetic'} — {_group(worlds)}; realism profile {profile}"
    if paper:
        txt += f"; paper column: {paper}"
    return txt + "._"
