"""Build synthetic sequences in KITTI layout: digital twins of KITTI 00-21 and procedural towns.

``ensure_twin(seq)`` / ``ensure_town(name)`` return a data ROOT (``ROOT/sequences/<seq>/...``,
``ROOT/poses/<seq>.txt``), built on first use into ``cache_dir()/twins/<seq>-<hash>/`` or
``cache_dir()/towns/<name>-<hash>/``; the hash covers every setting, the input files and
``GENERATOR_VERSION``. A build is written to a temporary folder and renamed into place, so a cache
entry is either complete or absent (two processes building the same entry both succeed).

A twin replays the real drive: ``poses/NN.txt``, ``times.txt`` and ``calib.txt`` are byte copies of the
KITTI files bundled with kitti-lang, and scans are simulated at the real poses with the real ``Tr``, with
one correction: KITTI's ground-truth height disagrees between passes over the same street (by up to
0.7 m on 00 and 3 m on 08), and a world has one ground, so each scan is cast with the sensor moved
vertically to sit ``SENSOR_HEIGHT`` above that ground (see ``sensor_height_shift_m`` in synth.json). Scans
registered with the ground-truth poses then disagree in height between passes, as real KITTI scans do.

KITTI publishes no ground truth for 11-21: their twins follow SemanticKITTI's SuMa poses (bundled, camera-0
frame like the ground truth), which are a SLAM estimate, not ground truth. The twin's ``poses/NN.txt`` is a
byte copy of them (within the twin it is the exact drive the scans were cast at), and ``synth.json``, the
source description of every command (:func:`twin_pose_note`) and the annotations say so.
"""

from __future__ import annotations

import math
import os
import shutil
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from collections.abc import Callable

import numpy as np

from kitti_lang.config import bundled_kitti_dir, cache_dir, load_sequences, stable_hash
from kitti_lang.errors import ConfigError, DataError
from kitti_lang.synth.writer import claim_output, require_same_build
from kitti_lang.truth.roadgraph import FILE_NAME as ROAD_GRAPH_FILE

# The generator's code version. It is part of every twin and town cache key (twin_key, town_key), of the identity a
# build is compared with before it replaces a sequence in an output root (_identity) and of synth.json ("generator").
# Settings are keyed by their values; code is keyed only by this constant, so BUMP IT BY HAND (synth-2, ...) in any
# commit that changes the bytes a twin or town writes (scans, labels, poses, roadgraph.json, synth.json) for the
# same seed, profile and settings -- under any profile, clean included -- or cached worlds built by the old code are
# silently reused. Do not bump it for changes that keep those bytes identical (speed-ups, refactors): every cache
# entry, and every report and network made on them, stays valid. Bumping it changes the clean keys pinned in
# tests/test_synth_profile.py (synth-1's: a33c12a74b7c0b1a for twin 00), which is the point; say so in the commit.
# Checked byte-identical, still synth-1: the speed-ups of issues 13/16 (twin 00 and 04, clean and kitti).
# synth-2 (issue 13, KITTI-like sensor and parked cars): the kitti profiles' reflectance drawn from real per-class
# quantiles, cars' zero reflectance by incidence angle, parked cars spread across their lane; the clean profile's
# scans and labels are byte-identical to synth-1's (checked on twin 00, frames 0-100), only its keys changed.
GENERATOR_VERSION = "synth-2"
# how a profiled twin's road network is derived (in its cache key): "clean" = the clean twin's junctions and
# side streets, moved to the profile's centre offset (synth/twin.py)
TWIN_ROAD_NETWORK = "clean"
TOWN_FRAMES_STEP = 10  # towns write a scan every 10th frame of the drive (like the default twin)
TWIN_SEQUENCES = tuple(f"{i:02d}" for i in range(22))
GT_SEQUENCES = tuple(f"{i:02d}" for i in range(11))  # KITTI's ground truth exists for these; 11-21 use SuMa poses
SUMA_NOTE = ("trajectory from SemanticKITTI's SuMa poses (a SLAM estimate, NOT ground truth: KITTI publishes no "
             "ground truth for 11-21)")

Progress = Callable[[int, int, str], None]


@dataclass
class BuildReport:
    root: Path
    seq: str
    kind: str
    n_frames: int
    frames_written: list[int]
    points_per_scan: tuple[int, int, int]  # min, median, max
    graph: dict
    seconds: dict = field(default_factory=dict)
    files: list[str] = field(default_factory=list)
    profile: str = "clean"

    def as_dict(self) -> dict:
        d = dict(self.__dict__)
        d["root"] = str(self.root)
        d["frames_written"] = {"count": len(self.frames_written), "first": self.frames_written[0] if self.frames_written else None,
                               "last": self.frames_written[-1] if self.frames_written else None}
        return d


def _settings_dump(**models) -> dict:
    from kitti_lang.synth.scenery import settings_record

    return {k: settings_record(v) for k, v in models.items()}


def _resolve_twin_profile(profile, seq: str, seed: int):
    from kitti_lang.synth.profiles import RealismProfile, twin_profile

    return profile if isinstance(profile, RealismProfile) else twin_profile(profile, seq, seed)


def _resolve_town_profile(profile, town):
    """(profile, town settings with the profile's street overrides) for a town."""
    from kitti_lang.synth.profiles import RealismProfile, town_profile
    from kitti_lang.synth.town import TownSettings

    prof = profile if isinstance(profile, RealismProfile) else town_profile(profile, town.seed)
    over = prof.town_overrides()
    return prof, (TownSettings(**{**town.model_dump(), **over}) if over else town)


def _frame_list(n: int, frames: slice | None, default_step: int) -> list[int]:
    sl = frames if frames is not None else slice(0, None, default_step)
    out = list(range(n))[sl]
    if not out:
        raise ConfigError(f"frame selection {sl.start}:{sl.stop}:{sl.step} selects no frame of {n}")
    return out


_FORK_WORLD = None  # the world handed to forked scan workers (inherited, not pickled)


def _die_with_parent(parent: int) -> None:
    """Linux: have the kernel kill this worker when the parent dies (even by SIGKILL); elsewhere the
    per-scan parent check in :func:`_scan_worker` stops it."""
    try:
        import ctypes
        import signal

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
    if os.getppid() != parent:  # the parent died before prctl took effect
        os._exit(1)


def _scan_worker(k: int, workers: int, frames: list[int], poses: np.ndarray, seq_dir: str, lidar, queue, world=None,
                 parent: int | None = None):
    from kitti_lang.synth.lidar import LidarSimulator, LidarSpec

    if parent is not None:
        _die_with_parent(parent)
    try:
        sim = LidarSimulator(world if world is not None else _FORK_WORLD, lidar or LidarSpec(), nthreads=1)
        vel, lab = Path(seq_dir) / "velodyne", Path(seq_dir) / "labels"
        for f in frames[k::workers]:
            if parent is not None and os.getppid() != parent:
                os._exit(1)  # nobody is waiting for these scans any more
            pts, lbl = sim.scan(poses[f], f)
            pts.tofile(vel / f"{f:06d}.bin")
            lbl.tofile(lab / f"{f:06d}.label")
            queue.put((f, len(pts)))
    except BaseException as e:  # report, never hang the parent
        queue.put(("error", f"{e.__class__.__name__}: {e}"))


def _simulate(world, poses: np.ndarray, frames: list[int], writer, progress: Progress | None, what: str, lidar=None,
              workers: int | None = None) -> float:
    """Simulate and write the scans of ``frames``; returns the seconds spent simulating.

    With ``workers`` > 1 (default: one per CPU, at most 4) the frames are shared among processes, each
    casting with one thread: open3d holds the GIL while casting, so processes, not threads, use the cores.
    Every scan depends only on (world, frame), so the bytes do not depend on the number of workers."""
    import multiprocessing as mp
    import sys

    global _FORK_WORLD
    workers = workers or min(4, os.cpu_count() or 1)
    workers = max(1, min(workers, len(frames) // 4 or 1))
    t0 = time.perf_counter()
    if workers == 1:
        from kitti_lang.synth.lidar import LidarSimulator, LidarSpec

        sim = LidarSimulator(world, lidar or LidarSpec())
        for k, f in enumerate(frames):
            pts, lab = sim.scan(poses[f], f)
            writer.add_scan(f, pts, lab)
            if progress:
                progress(k + 1, len(frames), what)
        writer.close()
        return time.perf_counter() - t0
    # fork shares the world for free, but is unsafe once open3d's thread pool exists in this process
    method = "fork" if "open3d" not in sys.modules and "fork" in mp.get_all_start_methods() else "spawn"
    ctx = mp.get_context(method)
    queue = ctx.Queue()
    _FORK_WORLD = world
    procs = [ctx.Process(target=_scan_worker, args=(k, workers, frames, poses, str(writer.seq_dir), lidar, queue,
                                                     None if method == "fork" else world, os.getpid()), daemon=True)
             for k in range(workers)]
    try:
        for p in procs:
            p.start()
        counts: dict[int, int] = {}
        while len(counts) < len(frames):
            try:
                f, n = queue.get(timeout=60)
            except Exception:
                dead = [p for p in procs if not p.is_alive() and p.exitcode not in (0, None)]
                if dead:
                    raise RuntimeError(f"scan worker exited with code {dead[0].exitcode}") from None
                continue
            if f == "error":
                raise RuntimeError(f"scan worker failed: {n}")
            counts[f] = n
            if progress:
                progress(len(counts), len(frames), what)
        for p in procs:
            p.join()
    finally:
        _FORK_WORLD = None
        for p in procs:
            if p.is_alive():
                p.terminate()
    writer.close()
    writer.written = list(frames)
    writer.points = [counts[f] for f in frames]
    return time.perf_counter() - t0


def twin_pose_source(seq: str) -> str:
    """Where the drive of ``seq``'s twin comes from: ``gt`` (KITTI ground truth, 00-10) or ``semantickitti``."""
    return "gt" if seq in GT_SEQUENCES else "semantickitti"


def twin_pose_note(seq: str) -> str:
    """'' for a twin on ground truth; the not-ground-truth warning for the twins of 11-21."""
    return "" if twin_pose_source(seq) == "gt" else SUMA_NOTE


def _bundled(seq: str) -> dict[str, Path]:
    b = bundled_kitti_dir()
    poses = b / "poses" / f"{seq}.txt" if twin_pose_source(seq) == "gt" else b / "sequences" / seq / "semantickitti_poses.txt"
    files = {"poses": poses, "calib": b / "sequences" / seq / "calib.txt",
             "times": b / "sequences" / seq / "times.txt"}
    for p in files.values():
        if not p.is_file():
            raise DataError(p, f"bundled KITTI file missing; kitti-lang ships poses, calib and times for {', '.join(TWIN_SEQUENCES)}")
    return files


def build_twin(seq: str, out_root: str | Path, frames: slice | None = None, seed: int = 0,
               progress: Progress | None = None, settings=None, scenery=None, lidar=None,
               workers: int | None = None, profile=None) -> BuildReport:
    """Write the digital twin of KITTI ``seq`` (00-21; 11-21 follow the SuMa poses) under ``out_root`` (KITTI layout).

    ``profile``: a realism profile name (see :mod:`kitti_lang.synth.profiles`; None: ``$KITTI_LANG_PROFILE``,
    else sequences.yaml) or a resolved :class:`RealismProfile`; ``settings``/``scenery``/``lidar`` given
    explicitly replace the profile's."""
    from kitti_lang.data.kitti import read_calib, read_poses
    from kitti_lang.frames import cam2world_to_velo2world
    from kitti_lang.synth.scenery import GroundModel, build_world
    from kitti_lang.synth.twin import twin_road_graph
    from kitti_lang.synth.writer import SequenceWriter

    seq = f"{int(seq):02d}" if str(seq).isdigit() else str(seq)
    if seq not in TWIN_SEQUENCES:
        raise ConfigError(f"--seq {seq}: digital twins exist for KITTI {TWIN_SEQUENCES[0]}-{TWIN_SEQUENCES[-1]}")
    prof = _resolve_twin_profile(profile, seq, seed)
    st, sc = settings or prof.twin, scenery or prof.scenery
    lidar = lidar or (None if prof.is_clean else prof.lidar)
    files = _bundled(seq)
    existing = claim_output(out_root, seq)  # before any work: refuse a root holding data we did not write
    t0 = time.perf_counter()
    gt = twin_pose_source(seq) == "gt"
    cam2world = read_poses(files["poses"], "ground-truth poses" if gt else "SemanticKITTI poses")
    velo2cam = read_calib(files["calib"])["Tr"]
    velo2world = cam2world_to_velo2world(cam2world, velo2cam)
    sel = _frame_list(len(cam2world), frames, 10)
    models = _models({"twin": st, "scenery": sc}, lidar)
    require_same_build(Path(out_root), existing, _identity("twin", seq, seed, len(cam2world), sel, models))
    meta = {"kind": "twin", "seq": seq, "seed": seed, "generator": GENERATOR_VERSION,
            "note": "digital twin of KITTI %s: roads follow the real ground-truth trajectory" % seq}
    if not gt:
        meta["note"] = f"digital twin of KITTI {seq}: roads follow the real drive, {SUMA_NOTE}"
        meta["poses"] = "semantickitti"
    if not prof.is_clean:  # (the clean graph's meta, and so roadgraph.json, stay as they were)
        meta["profile"] = prof.name
    if progress:
        progress(0, 2, f"twin {seq}: building the world")
    graph = twin_road_graph(velo2world, st, seed, meta)
    t1 = time.perf_counter()
    ground = GroundModel.from_poses(velo2world, graph.bounds(margin=sc.ground_reach + 20), fit=sc.ground_fit)
    world = build_world(graph, ground, sc, seed, keep_xy=velo2world[:, :2, 3])
    if progress:
        progress(2, 2, f"twin {seq}: building the world")
    t2 = time.perf_counter()
    sim_poses, shift = sensor_on_ground(velo2world, ground, getattr(lidar, "mount_pitch", None))
    w = SequenceWriter(out_root, seq)
    try:
        w.copy_calib(files["calib"])
        w.copy_times(files["times"])
        w.copy_poses(files["poses"])
        graph.save(w.seq_dir / ROAD_GRAPH_FILE)
        t_cast = _simulate(world, sim_poses, sel, w, progress, f"twin {seq}: simulating scans", lidar, workers)
    except BaseException:
        w.abort()
        raise
    t3 = time.perf_counter()
    a = np.abs(shift)
    extra = {"sensor_height_shift_m": {"median": round(float(np.median(a)), 3), "p99": round(float(np.percentile(a, 99)), 3),
                                       "max": round(float(a.max()), 3),
                                       "note": "scans are cast with the sensor moved vertically by this much so that it sits "
                                               "SENSOR_HEIGHT above the one ground all passes share; KITTI ground truth z "
                                               "disagrees between passes over the same street. poses/NN.txt is unchanged."}}
    if not gt:
        extra["poses"] = {"source": "semantickitti", "file": str(files["poses"].name),
                          "note": f"poses/{seq}.txt is a byte copy of SemanticKITTI's SuMa poses: {SUMA_NOTE}"}
    return _finish(w, "twin", len(cam2world), graph, world, {"graph": t1 - t0, "world": t2 - t1, "scans": t3 - t2, "simulate": t_cast},
                   models, seed, sel, extra, prof)


def build_town(name: str, out_root: str | Path, town=None, frames: slice | None = None,
               progress: Progress | None = None, scenery=None, lidar=None, workers: int | None = None,
               profile=None) -> BuildReport:
    """Write procedural town ``name`` (settings ``town``: a TownSettings) under ``out_root``; ``profile`` as
    for :func:`build_twin` (a KITTI-like profile also sets the town's lane width, parking and sidewalks)."""
    from kitti_lang.synth.scenery import build_world
    from kitti_lang.synth.town import TownSettings, make_town
    from kitti_lang.synth.writer import SequenceWriter, format_poses, parse_poses

    prof, st = _resolve_town_profile(profile, town or TownSettings())
    sc = scenery or prof.scenery
    lidar = lidar or (None if prof.is_clean else prof.lidar)
    existing = claim_output(out_root, name)  # before any work: refuse a root holding data we did not write
    models = _models({"town": st, "scenery": sc}, lidar)
    t0 = time.perf_counter()
    if progress:
        progress(0, 2, f"town {name}: building the world")
    graph, ground, velo2world, poly = make_town(st, name)
    sel = _frame_list(len(velo2world), frames, TOWN_FRAMES_STEP)
    require_same_build(Path(out_root), existing, _identity("town", name, st.seed, len(velo2world), sel, models))
    graph.meta.update({"kind": "town", "seq": name, "generator": GENERATOR_VERSION,
                       **({} if prof.is_clean else {"profile": prof.name})})
    t1 = time.perf_counter()
    world = build_world(graph, ground, sc, st.seed, keep_xy=poly)
    if progress:
        progress(2, 2, f"town {name}: building the world")
    t2 = time.perf_counter()
    files = _bundled("00")  # towns use KITTI 00's calibration (the same car and sensor rig)
    from kitti_lang.data.kitti import read_calib

    velo2cam = read_calib(files["calib"])["Tr"]
    cam2world = velo2cam @ velo2world @ np.linalg.inv(velo2cam)
    text = format_poses(cam2world)
    # simulate at the poses exactly as a reader will parse them from the file
    from kitti_lang.frames import cam2world_to_velo2world

    velo2world = cam2world_to_velo2world(parse_poses(text), velo2cam)
    w = SequenceWriter(out_root, name)
    try:
        w.copy_calib(files["calib"])
        w.write_times(np.arange(len(cam2world)) / st.rate_hz)
        (w.root / "poses" / f"{name}.txt").write_text(text)
        graph.save(w.seq_dir / ROAD_GRAPH_FILE)
        t_cast = _simulate(world, velo2world, sel, w, progress, f"town {name}: simulating scans", lidar, workers)
    except BaseException:
        w.abort()
        raise
    t3 = time.perf_counter()
    return _finish(w, "town", len(cam2world), graph, world, {"graph": t1 - t0, "world": t2 - t1, "scans": t3 - t2, "simulate": t_cast},
                   models, st.seed, sel, {}, prof)


def sensor_on_ground(velo2world: np.ndarray, ground, mount_pitch: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Poses moved vertically so the sensor is SENSOR_HEIGHT above ``ground`` along the car's up axis; and the shift.

    ``mount_pitch`` (deg, + = nose down; LidarSpec.mount_pitch): the sensor is instead levelled on ``ground``
    (pitch and roll of its slope over the car's base, as the towns' poses are) and pitched by this much. KITTI's
    ground-truth pitch disagrees with the slope of its own trajectory by about 1 % (00, 05, 07: the pose's
    forward axis climbs 1.0-1.4 % less than the path over every 50 m) while the real scans see the road at a
    steady slope in the sensor frame, so a twin cast with the pose's pitch sees its road climb ~2 % ahead
    (real 00: 0.7 %), which moves every ground ring. The vertical shift returned is that of the sensor."""
    from kitti_lang.synth.scenery import SENSOR_HEIGHT

    if mount_pitch is None:
        contact = velo2world[:, :3, 3] - SENSOR_HEIGHT * velo2world[:, :3, 2]
        shift = ground.height(contact[:, :2]) - contact[:, 2]
        out = velo2world.copy()
        out[:, 2, 3] += shift
        return out, shift
    from kitti_lang.synth.town import poses_on_ground

    fwd = velo2world[:, :3, 0]
    out = poses_on_ground(velo2world[:, :2, 3], np.arctan2(fwd[:, 1], fwd[:, 0]), ground)
    th = math.radians(mount_pitch)
    X, Z = out[:, :3, 0].copy(), out[:, :3, 2].copy()
    out[:, :3, 0] = math.cos(th) * X - math.sin(th) * Z
    out[:, :3, 2] = math.sin(th) * X + math.cos(th) * Z
    return out, out[:, 2, 3] - velo2world[:, 2, 3]


def _models(models: dict, lidar) -> dict:
    from kitti_lang.synth.lidar import LidarSpec

    return {**models, "lidar": lidar or LidarSpec()}


def _frames_info(n_frames: int, sel: list[int]) -> dict:
    return {"total": n_frames, "with_scans": len(sel), "first": sel[0], "last": sel[-1],
            "step": (sel[1] - sel[0]) if len(sel) > 1 else 1}


def _identity(kind: str, seq: str, seed: int, n_frames: int, sel: list[int], models: dict) -> dict:
    """What makes two builds the same (compared with the synth.json of a sequence already in the output root)."""
    return {"generator": GENERATOR_VERSION, "kind": kind, "seq": seq, "seed": seed, "settings": _settings_dump(**models),
            "frames": _frames_info(n_frames, sel)}


def _finish(w, kind, n_frames, graph, world, seconds, models, seed, sel, extra, prof) -> BuildReport:
    try:
        return _write_info(w, kind, n_frames, graph, world, seconds, models, seed, sel, extra, prof)
    except BaseException:
        w.abort()
        raise


def _write_info(w, kind, n_frames, graph, world, seconds, models, seed, sel, extra, prof) -> BuildReport:
    pts = np.array(w.points)
    rep = BuildReport(w.root, w.seq, kind, n_frames, sel, (int(pts.min()), int(np.median(pts)), int(pts.max())),
                      graph.summary(), {k: round(v, 2) for k, v in seconds.items()}, profile=prof.name)
    info = {"generator": GENERATOR_VERSION, "kind": kind, "seq": w.seq, "seed": seed, "profile": prof.record(),
            "settings": _settings_dump(**models), "frames": _frames_info(n_frames, sel),
            "points_per_scan": {"min": rep.points_per_scan[0], "median": rep.points_per_scan[1], "max": rep.points_per_scan[2]},
            "road_graph": rep.graph, "world": world.stats, **extra,
            "note": "ground truth road graph in roadgraph.json: for labels, annotations and metrics only; the replay loop must not read it"}
    w.write_json("synth.json", info)
    w.commit()
    rep.root = w.root
    rep.files = [str(p) for p in (w.seq_dir / "velodyne", w.seq_dir / "labels", w.seq_dir / "calib.txt", w.seq_dir / "times.txt",
                                  w.root / "poses" / f"{w.seq}.txt", w.seq_dir / ROAD_GRAPH_FILE, w.seq_dir / "synth.json")]
    return rep


# ---------------------------------------------------------------------------------------------------------
# cache


def _file_digest(p: Path) -> str:
    import hashlib

    return hashlib.sha256(p.read_bytes()).hexdigest()[:16]


def twin_key(seq: str, frames_step: int, seed: int, profile=None) -> str:
    """Cache key of a twin: its settings under ``profile`` (clean: as before profiles existed), inputs, version."""
    from kitti_lang.synth.profiles import profile_key

    prof = _resolve_twin_profile(profile, seq, seed)
    files = _bundled(seq)
    return stable_hash({"kind": "twin", "seq": seq, "frames_step": frames_step, "seed": seed, "version": GENERATOR_VERSION,
                        "settings": _settings_dump(twin=prof.twin, scenery=prof.scenery, lidar=prof.lidar),
                        "inputs": {k: _file_digest(p) for k, p in sorted(files.items())}, **profile_key(prof),
                        # a street profile's twin has the clean twin's road network (synth/twin.py); clean keys unchanged
                        **({} if prof.is_clean else {"road_network": TWIN_ROAD_NETWORK})})


def _town_settings(name: str):
    from kitti_lang.synth.town import TownSettings

    from kitti_lang.config import town_entry

    seqs = load_sequences()
    e = town_entry(name, seqs)
    if e is None:
        known = ", ".join(seqs.towns) or "none"
        raise ConfigError(f"no town {name!r} in sequences.yaml (towns: {known}; or NAME-seedS for another seed); "
                          "use `kitti-lang town --seed S` for others")
    return TownSettings(seed=e.seed, size_m=e.size_m, traffic_light_share=e.traffic_light_share)


def town_key(name: str, town, profile=None) -> str:
    """Cache key of a town: ``town`` settings (before the profile's overrides), the profile's, the calibration."""
    from kitti_lang.synth.profiles import profile_key

    prof, town = _resolve_town_profile(profile, town)
    return stable_hash({"kind": "town", "name": name, "frames_step": TOWN_FRAMES_STEP, "version": GENERATOR_VERSION,
                        "settings": _settings_dump(town=town, scenery=prof.scenery, lidar=prof.lidar),
                        "calib": _file_digest(_bundled("00")["calib"]), **profile_key(prof)})


def _cached_build(final: Path, build: Callable[[Path], object]) -> Path:
    if (final / "sequences").is_dir() and any(final.glob("sequences/*/synth.json")):
        return final
    final.parent.mkdir(parents=True, exist_ok=True)
    from kitti_lang.synth.writer import stale_tmp

    for old in final.parent.glob(f".tmp-{final.name}-*"):  # interrupted builds of this entry (process gone)
        if old.is_dir() and stale_tmp(old):
            shutil.rmtree(old, ignore_errors=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".tmp-{final.name}-p{os.getpid()}-", dir=final.parent))
    try:
        build(tmp)
        try:
            os.replace(tmp, final)
        except OSError:
            if any(final.glob("sequences/*/synth.json")):  # another process finished the same entry first
                shutil.rmtree(tmp, ignore_errors=True)
            else:
                shutil.rmtree(final, ignore_errors=True)
                os.replace(tmp, final)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return final


def ensure_twin(seq: str, progress: Progress | None = None, frames_step: int = 10, seed: int = 0,
                profile: str | None = None) -> Path:
    """The data root of KITTI ``seq``'s digital twin (scans every ``frames_step``-th frame) under realism
    ``profile`` (None: ``$KITTI_LANG_PROFILE``, else sequences.yaml), built on first use."""
    seq = f"{int(seq):02d}" if str(seq).isdigit() else str(seq)
    if seq not in TWIN_SEQUENCES:
        raise ConfigError(f"sequence {seq!r}: digital twins exist for KITTI {TWIN_SEQUENCES[0]}-{TWIN_SEQUENCES[-1]} only")
    if frames_step < 1:
        raise ConfigError(f"frames_step must be >= 1, got {frames_step}")
    prof = _resolve_twin_profile(profile, seq, seed)
    final = cache_dir() / "twins" / f"{seq}-{twin_key(seq, frames_step, seed, prof)}"
    return _cached_build(final, lambda tmp: build_twin(seq, tmp, slice(0, None, frames_step), seed, progress, profile=prof))


def ensure_town(name: str, progress: Progress | None = None, profile: str | None = None) -> Path:
    """The data root of the town ``name`` from sequences.yaml (sequence folder = the town's name) under realism
    ``profile`` (as for :func:`ensure_twin`), built on first use."""
    from kitti_lang.synth.profiles import town_profile

    town = _town_settings(name)
    prof = town_profile(profile, town.seed)
    final = cache_dir() / "towns" / f"{name}-{town_key(name, town, prof)}"
    return _cached_build(final, lambda tmp: build_town(name, tmp, town, None, progress, profile=prof))
