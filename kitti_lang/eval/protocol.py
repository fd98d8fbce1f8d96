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


def _compact(names: list[str]) -> str:
    """Worlds grouped by kind and role with their realism profiles folded in: 'twins of KITTI 04, 08
    (validation); towns town1-seed7 (validation); each clean and kitti (6 worlds)'."""
    from kitti_lang.config import split_world

    bases = list(dict.fromkeys(split_world(n)[0] for n in names))
    profs = list(dict.fromkeys(split_world(n)[1] or "clean" for n in names))
    txt = _group(bases)
    if len(profs) > 1:
        txt += "; each " + " and ".join(profs)
    elif profs and profs[0] != "clean":
        txt += f"; profile {profs[0]}"
    return txt + (f" ({len(names)} worlds)" if len(names) != len(bases) else "")


def _selection_text(sel: dict | None) -> str:
    """How a shipped checkpoint was selected, from its selection.json: where it was first chosen, and where (and
    against which candidates) it was checked again, with the outcome."""
    if sel is None:
        return "selection not recorded"
    if not sel.get("worlds"):
        return "no selection (one candidate, fixed epochs)"
    cands = sel.get("candidates") or {}
    chosen, inc = sel.get("chosen"), sel.get("incumbent")
    scores = {n: c.get("score") for n, c in cands.items()}

    def num(n):
        v = scores.get(n)
        return f"{v:.2f}" if isinstance(v, (int, float)) else "?"

    def short(n):  # 'cnn-d@outputs/wgn/cnn-d-kr-ft' -> 'cnn-d-kr-ft'
        return Path(str(cands.get(n, {}).get("checkpoint") or n)).name

    others = [n for n in cands if n != inc] if inc else [n for n in cands if n != chosen]
    if inc and others:
        n_other = "one candidate" if len(others) == 1 else f"{len(others)} candidates"
        vs = ", ".join(f"{short(o)} {num(o)}" for o in others)
        verdict = (f"kept (validation score: shipped {num(inc)} vs {vs})" if chosen == inc
                   else f"replaced by {short(chosen)} (validation score {num(chosen)} vs shipped {num(inc)})")
        now = f"checked on validation worlds ({_compact(sel['worlds'])}) against {n_other} and {verdict}"
    else:
        now = f"selected on {_compact(sel['worlds'])}"
    prev = sel.get("previous") or {}
    if prev.get("protocol_ok") is False and prev.get("worlds"):
        return (f"**first selected on test worlds** ({_group(prev['worlds'])}; so its test numbers are not clean "
                f"test numbers), then re-{now}")
    if sel.get("protocol_ok") is False:
        return now + " (**test worlds: these test numbers are not clean test numbers**)"
    return now


def seen_lines(models=("cnn-d", "ed", "ed-nosem")) -> list[str]:
    lines = []
    for m, p in shipped_provenance(models).items():
        lines.append(f"{MODEL_NAMES.get(m, m)}: trained on {_group(p['train']) or '?'}; fine-tuned on "
                     f"{_group(p['finetune']) if p['finetune'] else 'nothing'}; {_selection_text(p['selection'])}")
    return lines


def protocol_line(sequences=None) -> str:
    """The evaluation protocol of sequences.yaml in one line: the worlds of each role."""
    from kitti_lang.config import load_sequences

    seqs = sequences or load_sequences()

    def twins(role):
        return [k for k, e in seqs.kitti.items() if e.role == role]

    def towns(role):
        return [n for n, e in seqs.towns.items() if e.role == role]

    def seeds(role):
        return getattr(seqs.town_seeds, role, [])

    def part(role):
        bits = []
        if twins(role):
            bits.append("twins of " + ", ".join(twins(role)))
        if towns(role):
            bits.append(", ".join(towns(role)))
        if seeds(role):
            bits.append("the towns of seeds " + ", ".join(map(str, seeds(role))))
        return (", ".join(bits[:-1]) + " and " + bits[-1] if len(bits) > 1 else "".join(bits)) or "none"

    return (f"train = {part('train')} (training towns); fine-tune = {part('finetune')}; validation = "
            f"{part('validation')} (every selection and tuning); test = {part('test')} (reported once, never used "
            "to choose)")


def seen_on_page(worlds: list[str], models=("cnn-d", "ed", "ed-nosem")) -> str:
    """Which worlds of a page the shipped networks saw in training, fine-tuning or selection (a training town's
    rows are not held-out numbers), or that none was."""
    from kitti_lang.config import split_world

    def base(n):
        return split_world(n)[0]

    page = {base(w) for w in worlds}
    seen: dict[str, list[str]] = {}
    for m, p in shipped_provenance(models).items():
        name = MODEL_NAMES.get(m, m)
        sel = p["selection"] or {}
        for w in p["train"]:
            if base(w) in page:
                seen.setdefault(f"{base(w)}: training", []).append(name)
        for w in p["finetune"]:
            if base(w) in page:
                seen.setdefault(f"{base(w)}: fine-tuning", []).append(name)
        for w in sel.get("worlds") or []:
            if base(w) in page:
                seen.setdefault(f"{base(w)}: selection", []).append(name)
        for w in (sel.get("previous") or {}).get("worlds") or []:
            if base(w) in page:
                seen.setdefault(f"{base(w)}: first selection", []).append(name)
    if not seen:
        return "none (no world of this page was read by training, fine-tuning or selection)"
    notes = []
    if any(k.endswith((": training", ": fine-tuning")) for k in seen):
        notes.append("the rows of a world seen in training or fine-tuning are not held-out results")
    if any(k.endswith("first selection") for k in seen):
        notes.append("those of a world a checkpoint was first selected on are not clean test numbers")
    return "; ".join(f"{k} ({', '.join(dict.fromkeys(v))})" for k, v in seen.items()) + "".join(
        f"; {n}" for n in notes)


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
             f"> - **Protocol** (sequences.yaml): {protocol_line()}.",
             f"> - **Worlds of this page seen by the networks:** {seen_on_page(worlds, models)}."]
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
