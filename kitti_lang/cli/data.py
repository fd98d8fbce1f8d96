"""`kitti-lang check` and `kitti-lang poses`: validate a sequence, run and evaluate pose sources."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from kitti_lang.cli.common import console, err_console, progress_bar, root_option, seq_option


def check(
    seq: str = seq_option(),
    root: Path = root_option(),
    as_json: bool = typer.Option(False, "--json", help="Print the summary as JSON."),
) -> None:
    """Validate a sequence (scans, labels, calib, times, poses) and print a summary.

    Every scan and label file is read in full (NaN or infinite coordinates are refused; class ids that
    are not SemanticKITTI's are reported). Exits 1 with one line naming the file and the problem on bad data. A partial sequence (fewer
    scans than frames in times.txt) is reported and usable.

    Example: kitti-lang check --seq 00 --root ../shared/kitti/scans
    """
    from kitti_lang.data.check import check_sequence
    from kitti_lang.sources import open_sequence

    with progress_bar() as prog:
        sequence, info = open_sequence(seq, root, progress=prog)
        s = check_sequence(sequence, progress=prog)
    for w in s.warnings:
        err_console.print(f"[yellow]warning: {w}[/yellow]")
    if as_json:
        console.print_json(json.dumps({"source": info.as_dict(), **s.as_dict()}))
        return
    console.print(f"[bold]{info.describe()}[/bold]")
    part = f" (partial: {s.n_scans} of {s.n_frames} frames have scans)" if s.partial else ""
    console.print(f"frames        {s.n_frames} in times.txt, {s.n_scans} scans present{part}, {s.n_labels} with labels")
    console.print(f"points/scan   min {s.points_min:,}  median {s.points_median:,}  max {s.points_max:,}")
    console.print(f"calib         {s.calib_file}" + (" (bundled KITTI copy; none under the root)" if s.calib_bundled else "") + ", Tr present")
    console.print(f"time span     {s.time_span_s:.1f} s")
    for name, p in s.poses.items():
        console.print(f"poses {name:<14s}{p['count']} poses, trajectory {p['length_m']:.1f} m "
                      f"({p['length_present_m']:.1f} m over present scans) from {p['file']}" + (" (bundled)" if p["bundled"] else ""))
    if not s.poses:
        console.print("poses         none (use --poses kiss-icp where a pose source is needed)")
    if s.class_mix:
        top = ", ".join(f"{k} {v:.1%}" for k, v in list(s.class_mix.items())[:8])
        console.print(f"labels        frame {s.class_mix_frame}: {top}")


def poses(
    seq: str = seq_option(),
    root: Path = root_option(),
    source: str = typer.Option("kiss-icp", "--poses", help="Pose source: gt, semantickitti or kiss-icp."),
    out: Path = typer.Option(None, "--out", help="Write the velodyne poses (KITTI 12-float format, velo2world) here."),
) -> None:
    """Compute a pose source for a sequence and, when ground truth exists, report its drift
    (KITTI devkit segment metric over 100-800 m, and ATE).

    Example: kitti-lang poses --seq 00 --root ../shared/kitti/scans --poses kiss-icp
    """
    import numpy as np

    from kitti_lang.data.poses import kiss_icp_poses, velo2world_from_source
    from kitti_lang.safeio import atomic_path, check_output_file
    from kitti_lang.sources import open_sequence

    if out:
        check_output_file(out, "--out")  # before KISS-ICP runs

    with progress_bar() as prog:
        sequence, info = open_sequence(seq, root, progress=prog)
        console.print(info.describe())
        report = None
        if source == "kiss-icp":
            T, report = kiss_icp_poses(sequence, progress=prog)
        else:
            T = velo2world_from_source(sequence, source)
    frames = sequence.frames
    console.print(f"{source}: {len(frames)} poses over present scans, path {sequence.trajectory_length(T[frames]):.1f} m")
    if report is not None:
        console.print(f"drift vs ground truth: {report.describe()}")
    if out:
        with atomic_path(out) as tmp:
            np.savetxt(tmp, T[frames][:, :3, :].reshape(len(frames), 12), fmt="%.6e")
        console.print(f"wrote {out}")


def register(app: typer.Typer) -> None:
    register_cache(app)
    app.command()(check)
    app.command()(poses)


def cache(
    clean: bool = typer.Option(False, "--clean", help="Remove the entries listed (see --older-than)."),
    older_than: float = typer.Option(0.0, "--older-than", help="Only entries not modified for this many days."),
    stale: bool = typer.Option(False, "--stale", help="Only the stale entries: worlds of an older generator "
                               "version and what was built from them (the current code never reads them)."),
) -> None:
    """List the cache (twins, towns, map databases, KISS-ICP poses, datasets, the NLE decoder compiled by
    numba) with sizes, marking the stale entries (left by older generator versions); --clean removes the
    entries listed as kitti-lang's and says which, --clean --stale only the stale ones. Anything in the cache
    folder that kitti-lang did not write is listed and never removed.

    Example: kitti-lang cache --clean --stale
    """
    from kitti_lang.cachetool import check_older_than, remove, scan_cache
    from kitti_lang.config import cache_dir

    check_older_than(older_than)
    root = cache_dir()
    entries = scan_cache(root, older_than, stale_only=stale)
    total = freed = stale_size = 0
    foreign = 0
    for e in entries:
        mark = ""
        if e.state == "foreign":
            foreign += 1
            mark = "  left alone: not written by kitti-lang"
        else:
            total += e.size
            stale_size += e.size if e.stale else 0
            if clean and e.removable:
                try:
                    remove(e)
                except OSError as err:
                    mark = f"  not removed ({err.strerror or err})"
                else:
                    freed += e.size
                    mark = "  removed"
            elif e.state == "tmp":
                mark = f"  {e.why}"
            if e.stale:
                mark += f"  ({e.stale})" if mark else f"  {e.stale}"
        console.print(f"{e.rel(root):<60s} {e.size / 2**20:10.1f} MiB{mark}")
    console.print(f"cache {root}: {total / 2**30:.2f} GiB" + (f", freed {freed / 2**30:.2f} GiB" if clean else "")
                  + (f"; {foreign} foreign item(s) left alone" if foreign else ""))
    if stale_size and not clean:
        console.print(f"{stale_size / 2**30:.2f} GiB of it is stale: `kitti-lang cache --clean --stale` removes it")


def register_cache(app: typer.Typer) -> None:
    app.command()(cache)
