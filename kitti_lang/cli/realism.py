"""`kitti-lang realism`: how far the digital twin is from real KITTI at the same poses (reports/realism.*)."""

from __future__ import annotations

import os
from pathlib import Path

import typer

from kitti_lang.cli.common import command_line, console, parse_frames, progress_bar


def realism(
    root: Path = typer.Option(None, "--root", help="Real KITTI root holding the sequence's scans (default: "
                              "$KITTI_ROOT; the report uses ../shared/kitti/drive00)."),
    seq: str = typer.Option("00", "--seq", "-s", help="KITTI sequence (00-10: one with a digital twin)."),
    profile: str = typer.Option("clean", "--profile", help="Twin realism profile(s), comma-separated; the first "
                                "is the baseline column (clean: today's generator)."),
    twin_root: Path = typer.Option(None, "--twin-root", help="Use this KITTI-layout twin root (it must hold the "
                                   "frames) instead of building the twin; one profile only, named by --profile."),
    frames: str = typer.Option(None, "--frames", help="Frames to compare, A:B[:STEP] (B exclusive). Default: "
                               "every frame with a real scan."),
    fast: bool = typer.Option(False, "--fast", help="Per-scan statistics on every 10th frame, single-scan and map "
                              "BEVs on the labelled frames, no occupancy databases (seconds)."),
    out: Path = typer.Option(Path("reports"), "--out", help="Folder for realism.md, realism.csv, realism.png."),
    seed: int = typer.Option(0, "--seed", help="Seed of the twin's world (the default twin's is 0)."),
    draws: int = typer.Option(8, "--draws", min=0, help="Scenery draws: the semantic measures also on twins of world "
                              "seeds --seed .. --seed+N-1 built at the labelled frames (a few seconds each), to show "
                              "how much of each distance is one street's random scenery; 0: none (--fast: none)."),
) -> None:
    """Compare real KITTI scans with the twin's simulated scans at the same frames and poses: per scan
    (returns, range, rings, share < 3 m, reflectance, class shares), per BEV (single-scan and map BEVs:
    per-channel IoU and class-share L1; occupancy BEVs from geometry-only databases), with a distance
    between the two distributions of each statistic. Writes realism.md (the first profile as the
    baseline column), realism.csv and realism.png (real and twin BEVs side by side).

    Example: kitti-lang realism --root ../shared/kitti/drive00 --profile clean
    """
    from kitti_lang.data.kitti import KittiSequence
    from kitti_lang.eval.realism import realism_summary, scenery_draws, twin_for_frames
    from kitti_lang.eval.realism_report import write_report

    profiles = _profiles(profile, twin_root)
    root, seq = _real_root(root, seq)
    real = KittiSequence(root, seq)
    sel = _frames(real, frames, root)
    if twin_root is not None:
        from kitti_lang.errors import ConfigError
        from kitti_lang.eval.realism import twin_profile_of

        built = twin_profile_of(twin_root, seq)
        if built != profiles[0]:
            raise ConfigError(f"--twin-root {twin_root} was built with profile {built!r}, not --profile {profiles[0]!r}")
    results, twins = {}, {}
    with progress_bar() as prog:
        for p in profiles:
            troot = twin_root.expanduser().resolve() if twin_root is not None else twin_for_frames(seq, sel, p, seed, prog)
            twins[p] = str(troot)
            twin = KittiSequence(troot, seq)
            results[p] = realism_summary(real, twin, sel, fast=fast, keep_bevs=True, progress=prog)
            lab = results[p]["frames"]["labelled"]
            if draws and not fast and lab and twin_root is None:
                results[p]["draws"] = scenery_draws(real, seq, lab, p, range(seed, seed + draws), progress=prog,
                                                    known={seed: results[p]})  # the twin's own draw is measured
    info = {"command": command_line(), "seq": seq,
            "real": {"root": str(root), "kind": "kitti"}, "twins": twins,
            "settings": {"frames": f"{int(sel[0])}..{int(sel[-1])} ({len(sel)})", "fast": fast, "seed": seed, "draws": draws,
                         "profiles": profiles, "poses": "gt", "map": "MapDBSettings() defaults", "bev": "BevSpec() defaults"}}
    paths = write_report(results, out, info)
    _print_results(results)
    for k, v in paths.items():
        console.print(f"wrote {v}")


def _profiles(profile: str, twin_root: Path | None) -> list[str]:
    from kitti_lang.errors import ConfigError

    profiles = [p.strip() for p in profile.split(",") if p.strip()]
    if not profiles:
        raise ConfigError("--profile: name at least one profile (clean, ...)")
    if twin_root is not None and len(profiles) != 1:
        raise ConfigError("--twin-root takes one profile (the one that built it)")
    return profiles


def _real_root(root: Path | None, seq: str) -> tuple[Path, str]:
    """The real KITTI root (--root, else $KITTI_ROOT) and the sequence id; refused unless it holds real scans."""
    from kitti_lang.errors import ConfigError, DataError
    from kitti_lang.sources import has_real_scans, synthetic_kind

    if root is None:
        env = os.environ.get("KITTI_ROOT")
        if not env:
            raise ConfigError("--root: give the real KITTI root (or set $KITTI_ROOT), e.g. ../shared/kitti/drive00")
        root = Path(env)
    root = root.expanduser().resolve()
    seq = f"{int(seq):02d}" if seq.isdigit() else seq
    if not has_real_scans(root, seq):
        raise DataError(root / "sequences" / seq / "velodyne", "no real scans of this sequence under --root")
    if synthetic_kind(root, seq):
        raise DataError(root / "sequences" / seq, "holds a synthetic world (synth.json), not real scans; --root "
                        "must be real KITTI")
    return root, seq


def _frames(real, frames: str | None, root: Path):
    """The frames with a real scan that --frames selects."""
    from kitti_lang.errors import ConfigError

    sel = real.frames
    sl = parse_frames(frames)
    if sl is not None:
        sel = sel[(sel >= (sl.start or 0)) & (sel < (sl.stop if sl.stop is not None else 1 << 62))]
        sel = sel[(sel - sel[0]) % (sl.step or 1) == 0] if len(sel) else sel
    if len(sel) == 0:
        raise ConfigError(f"--frames {frames}: selects no frame with a real scan under {root}")
    return sel


def _print_results(results: dict) -> None:
    for p, r in results.items():
        t = r["targets"]
        console.print(f"[bold]profile {p}[/bold] ({r['seconds']['total']:.0f} s): " + ", ".join(
            f"{k.replace('_', ' ')} {v['value']:.3f} ({'met' if v['met'] else 'not met'}, target {v['target']})"
            for k, v in t.items()))
        for m in r["measures"]:
            if m["group"] != "single_scan" or m["measure"].endswith(("road_iou", "class_l1")):
                console.print(f"  {m['measure']:24s} {m['distance'] if m['distance'] is not None else '–':>8}  {m['summary']}")


def register(app: typer.Typer) -> None:
    app.command()(realism)
