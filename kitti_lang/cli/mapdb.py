"""`kitti-lang build-db` and `kitti-lang bev`: the registered semantic map of a sequence and its BEV."""

from __future__ import annotations

import json
import math
from pathlib import Path

import typer

from kitti_lang.cli.common import console, parse_frames, progress_bar, root_option, seq_option

POSES_HELP = "Pose source: gt (KITTI ground truth), semantickitti (SuMa) or kiss-icp (odometry, cached)."
FRAMES_HELP = "Frames to register, A:B[:STEP] (B exclusive), e.g. 0:1000:2. Default: every frame with a scan."
GEOMETRY_HELP = ("Register every frame from its geometry alone, labelled or not (no label is read, every point "
                 "unlabelled): a geometry-only database for occupancy BEVs.")
CACHE_HELP = "Database folder root (default: the per-user cache, $KITTI_LANG_CACHE/mapdb or ~/.cache/kitti-lang/mapdb)."


def _settings(voxel: float, max_range: float, geometry_only: bool = False):
    from kitti_lang.mapdb import MapDBSettings

    from pydantic import ValidationError

    from kitti_lang.errors import ConfigError

    try:
        extra = {"unlabelled_frames": "geometry"} if geometry_only else {}
        return MapDBSettings(voxel_size=voxel, max_range=max_range, **extra)
    except ValidationError as e:
        err = e.errors()[0]
        where = ".".join(str(p) for p in err["loc"]) or "settings"
        opt = {"voxel_size": "--voxel", "max_range": "--max-range"}.get(where, where)
        raise ConfigError(f"map settings: {opt} ({where}): {err['msg']}") from None


def _open_db(seq, root, poses, frames, cache_dir, voxel, max_range, workers, force=False, geometry_only=False):
    """Open the sequence and its database (building it if needed); prints the data source."""
    from kitti_lang.mapdb import MapDB
    from kitti_lang.mapdb.build import build_from_plan, db_path, is_built, plan_for_sequence
    from kitti_lang.sources import open_sequence

    settings = _settings(voxel, max_range, geometry_only)
    if cache_dir is not None:
        from kitti_lang.safeio import check_output_dir

        check_output_dir(cache_dir, "--cache-dir")  # before any work
    with progress_bar() as prog:
        sequence, info = open_sequence(seq, root, progress=prog)
        console.print(f"[bold]{info.describe()}[/bold]")
        plan = plan_for_sequence(sequence, poses, parse_frames(frames), settings, source_info=info)
        hit = is_built(db_path(plan, settings, cache_dir)) and not force
        path = build_from_plan(plan, settings, db_root=cache_dir, force=force, workers=workers, progress=prog)
    return MapDB.open(path), hit, info


def build_db_cmd(
    seq: str = seq_option(),
    root: Path = root_option(),
    poses: str = typer.Option("gt", "--poses", help=POSES_HELP),
    frames: str = typer.Option(None, "--frames", help=FRAMES_HELP),
    cache_dir: Path = typer.Option(None, "--cache-dir", help=CACHE_HELP),
    voxel: float = typer.Option(0.2, "--voxel", help="Voxel size (m); one point per voxel, majority class."),
    max_range: float = typer.Option(40.0, "--max-range", help="Drop returns farther than this from the LiDAR (m)."),
    workers: int = typer.Option(2, "--workers", help="Threads reading and voxelising scans."),
    force: bool = typer.Option(False, "--force", help="Rebuild even if the cache holds this database."),
    as_json: bool = typer.Option(False, "--json", help="Print the database's meta.json."),
    geometry_only: bool = typer.Option(False, "--geometry-only", help=GEOMETRY_HELP),
) -> None:
    """Build the registered semantic point database of a sequence (cached; a rebuild with the same inputs
    and settings is a cache hit).

    Scans are range-filtered, moving objects and outliers dropped, registered with the pose source, and
    voxelised with the majority class per voxel; the result is tiled for fast queries at any pose.

    Frames without SemanticKITTI labels are skipped (the map is semantic); --geometry-only registers every
    frame without reading any label: a geometry-only map for occupancy BEVs (Baseline 1, the realism report).

    Example: kitti-lang build-db --seq 00 --root ../shared/kitti/scans
    """
    db, hit, _ = _open_db(seq, root, poses, frames, cache_dir, voxel, max_range, workers, force, geometry_only)
    if as_json:
        console.print_json(json.dumps(db.meta))
        return
    _print_db(db, hit)


def _print_db(db, hit: bool) -> None:
    m = db.meta
    st, fr = m["stats"], m["frames"]
    skipped = ", ".join(f"{v} {k.replace('_', ' ')}" for k, v in fr.items()
                        if k in ("missing_scan", "no_pose", "unlabelled") and v)
    console.print(("cache hit: " if hit else "built: ") + str(db.path))
    console.print(f"frames        {fr['used']} registered ({fr['first']}..{fr['last']}) with {m['poses']} poses"
                  + (f"; skipped: {skipped}" if skipped else ""))
    console.print(f"points        {st['points_in']:,} read, {st['points_kept']:,} kept "
                  f"({st['points_range']:,} out of range, {st['points_dropped_class']:,} moving/outlier)")
    console.print(f"map           {st['voxels']:,} voxels of {m['settings']['voxel_size']} m in {st['tiles']:,} tiles "
                  f"of {m['tile_size_m']:.1f} m; bounds x {m['bounds']['min'][0]:.0f}..{m['bounds']['max'][0]:.0f} "
                  f"y {m['bounds']['min'][1]:.0f}..{m['bounds']['max'][1]:.0f} m")
    if db.geometry_only:
        console.print("labels        none read: a geometry-only database (every point unlabelled, nothing dropped "
                      "by class); it gives occupancy BEVs only (bev --occupancy --geometry-only)")
    elif fr.get("unlabelled"):
        console.print(f"note          {fr['unlabelled']} frames without labels were skipped; --geometry-only "
                      "registers them too, for occupancy BEVs")
    if not hit:
        console.print(f"time          {st['build_s']:.1f} s ({st['scans_per_s']:.0f} scans/s)")


def bev_cmd(
    seq: str = seq_option(),
    frame: int = typer.Option(..., "--frame", "-f", help="Frame whose recorded pose is the query pose."),
    root: Path = root_option(),
    yaw_offset: float = typer.Option(0.0, "--yaw-offset", help="Turn the query pose by this many degrees (left +)."),
    dx: float = typer.Option(0.0, "--dx", help="Move the query pose forward by this many metres (frame's ego frame)."),
    dy: float = typer.Option(0.0, "--dy", help="Move the query pose left by this many metres (frame's ego frame)."),
    png: Path = typer.Option(None, "--png", help="Write the BEV picture here (legend, ego marked)."),
    npy: Path = typer.Option(None, "--npy", help="Write the (9, H, W) uint8 one-hot BEV here (or (2, H, W) with --occupancy)."),
    occupancy: bool = typer.Option(False, "--occupancy", help="The occupancy variant (Baseline 1): [free, occupied]."),
    poses: str = typer.Option("gt", "--poses", help=POSES_HELP),
    frames: str = typer.Option(None, "--frames", help="Frames of the database to use. " + FRAMES_HELP),
    cache_dir: Path = typer.Option(None, "--cache-dir", help=CACHE_HELP),
    resolution: float = typer.Option(0.25, "--resolution", help="BEV cell size (m)."),
    size: int = typer.Option(128, "--size", help="BEV cells on a side; the ego stays at 13/16 of the height, centred."),
    geometry_only: bool = typer.Option(False, "--geometry-only", help="With --occupancy: " + GEOMETRY_HELP),
) -> None:
    """Write the BEV at the pose of a frame, optionally perturbed: the map database is queried at that
    (virtual) pose and projected to the paper's 9 channels.

    Example: kitti-lang bev --seq 00 --root ../shared/kitti/scans --frame 0 --png bev.png
    """
    from kitti_lang.bev import BevSpec
    from kitti_lang.errors import ConfigError
    from kitti_lang.mapdb import perturb

    _check_bev_options(size, dx, dy, yaw_offset, resolution, png, npy, occupancy, geometry_only)
    spec = BevSpec(resolution=resolution, rows=size, cols=size, ego_row=round(size * 13 / 16), ego_col=size // 2)
    db, _, info = _open_db(seq, root, poses, frames, cache_dir, 0.2, 40.0, 2, geometry_only=geometry_only)
    pose = perturb(db.frame_pose2d(frame), dx, dy, math.radians(yaw_offset))
    bx0, by0, bx1, by1 = db.bounds
    reach = max(spec.rows, spec.cols) * spec.resolution  # farther than this outside the map: an empty BEV
    off = math.hypot(max(bx0 - pose[0], 0.0, pose[0] - bx1), max(by0 - pose[1], 0.0, pose[1] - by1))
    if off > reach:
        raise ConfigError(f"--dx {dx:g} / --dy {dy:g}: the query pose (x {pose[0]:.6g}, y {pose[1]:.6g}) is "
                          f"{off:.3g} m outside the map of sequence {db.seq} (x {bx0:.0f}..{bx1:.0f}, "
                          f"y {by0:.0f}..{by1:.0f} m); the BEV would be empty")
    if not (db.frames.min() <= frame <= db.frames.max()):
        console.print(f"[yellow]note: frame {frame} is outside the registered frames {db.frames.min()}..{db.frames.max()}; "
                      "the map may not cover its pose[/yellow]")
    where = f"pose x {pose[0]:.2f} m, y {pose[1]:.2f} m, yaw {math.degrees(pose[2]):.1f} deg"
    title = (f"{info.kind} {db.seq} frame {frame} ({db.poses} poses)"
             + (f", perturbed dx {dx:+.1f} dy {dy:+.1f} m yaw {yaw_offset:+.0f} deg" if (dx or dy or yaw_offset) else ""))
    if png is None and npy is None:
        from kitti_lang.safeio import check_output_file

        png = check_output_file(Path("outputs") / "bev" / f"{db.seq}-{frame:06d}{'-occ' if occupancy else ''}.png", "--png")
    _write_bev(db, pose, spec, occupancy, png, npy, where, title)
    for p in (png, npy):
        if p:
            console.print(f"wrote {p}")


def _check_bev_options(size, dx, dy, yaw_offset, resolution, png, npy, occupancy, geometry_only) -> None:
    """The options of ``bev``, refused before any work."""
    from kitti_lang.errors import ConfigError
    from kitti_lang.safeio import check_output_file

    if size < 8:
        raise ConfigError(f"--size {size}: the BEV needs at least 8 cells on a side")
    for opt, v in (("--dx", dx), ("--dy", dy), ("--yaw-offset", yaw_offset), ("--resolution", resolution)):
        if not math.isfinite(v):
            raise ConfigError(f"{opt} {v}: expected a finite number")
    if resolution <= 0:
        raise ConfigError(f"--resolution {resolution}: the cell size must be positive (metres)")
    if png is not None:
        check_output_file(png, "--png", (".png",))  # before any work
    if npy is not None:
        check_output_file(npy, "--npy", (".npy",))  # np.save would append .npy to any other name
    if geometry_only and not occupancy:
        raise ConfigError("--geometry-only: a geometry-only database has no semantic BEV; add --occupancy")


def _write_bev(db, pose, spec, occupancy: bool, png, npy, where: str, title: str) -> None:
    """The BEV (or occupancy BEV) at ``pose``: its class shares on the console, the .npy and the .png."""
    import numpy as np

    from kitti_lang.bev import one_hot
    from kitti_lang.data.labels import BEV_CHANNELS
    from kitti_lang.safeio import atomic_path

    if occupancy:
        from kitti_lang.bev.render import render_occupancy_png

        occ = db.occupancy(*pose, spec)
        console.print(f"{where}; free {occ[0].mean():.1%}, occupied {occ[1].mean():.1%}, "
                      f"unobserved {1 - occ.sum(0).mean():.1%} of {spec.rows}x{spec.cols} cells at {spec.resolution} m")
        if npy:
            with atomic_path(npy) as tmp, open(tmp, "wb") as fh:
                np.save(fh, occ)
        if png:
            with atomic_path(png) as tmp:
                render_occupancy_png(occ, tmp, spec, title + ", occupancy")
        return
    from kitti_lang.bev.render import render_bev_png

    img = db.bev(*pose, spec)
    frac = np.bincount(img.ravel(), minlength=len(BEV_CHANNELS)) / img.size
    console.print(f"{where}; " + ", ".join(f"{n} {f:.1%}" for n, f in zip(BEV_CHANNELS, frac) if f > 0))
    if npy:
        with atomic_path(npy) as tmp, open(tmp, "wb") as fh:
            np.save(fh, one_hot(img))
    if png:
        with atomic_path(png) as tmp:
            render_bev_png(img, tmp, spec, title)


def register(app: typer.Typer) -> None:
    app.command("build-db")(build_db_cmd)
    app.command("bev")(bev_cmd)
