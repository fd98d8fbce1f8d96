"""Making and checking route annotation files (``kitti-lang annotate``): which routes a sequence gets, and which
committed routes are drivable as written. The ground truth comes from the twin's road graph and drive
(:func:`kitti_lang.replay.drivable.twin_drive`), as for the annotations themselves."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from kitti_lang.errors import KittiLangError
from kitti_lang.replay.annotations import (Annotations, annotations_dir, generate_routes, generate_skip_routes,
                                           load_annotations)
from kitti_lang.replay.drivable import REPLAY_PROFILES, Problem, check_annotations, check_route, twin_drive

MIN_TURN_ROUTES = 3  # a drive with fewer routes of turns (01 is a motorway) also gets straight routes past junctions
MAX_SKIP_ROUTES = 6


@dataclass(frozen=True)
class Made:
    """The annotations made for a sequence and the routes dropped as not drivable, with their problems."""

    annotations: Annotations
    dropped: dict[str, tuple[list[str], list[Problem]]]  # route id -> (encoding, problems)


def make_annotations(seq: str, seed: int = 0) -> Made:
    """Routes of 1-3 turns along the drive of KITTI ``seq`` (plus straight routes past junctions where it hardly
    turns), those not drivable as written dropped; ``made_by`` records how."""
    from kitti_lang.synth.build import TWIN_SEQUENCES, twin_key, twin_pose_note

    seq = f"{int(seq):02d}" if seq.isdigit() else seq
    if seq not in TWIN_SEQUENCES:
        raise KittiLangError(f"--seq {seq}: annotations are made for KITTI {TWIN_SEQUENCES[0]}-{TWIN_SEQUENCES[-1]} "
                             "(their twins' road graphs give the junctions)")
    xy, graph = twin_drive(seq)  # the twin's road graph, derived as the twin build derives it (no scans needed)
    routes = generate_routes(seq, xy, graph, seed=seed)
    if len(routes) < MIN_TURN_ROUTES:
        skips = generate_skip_routes(seq, xy, graph, seed=seed)
        used = [(r.start_frame, r.end_frame) for r in routes]
        routes += [r for r in skips if all(r.end_frame < a or r.start_frame > b for a, b in used)][:MAX_SKIP_ROUTES]
        routes.sort(key=lambda r: r.start_frame)
    if not routes:
        raise KittiLangError(f"sequence {seq}: no route found along the drive (seed {seed}); nothing written")
    # drivable as written in every world the routes are replayed in: the twin under each realism profile
    worlds = [(xy, graph)] + [twin_drive(seq, profile=p) for p in REPLAY_PROFILES if p != "clean"]
    kept, dropped = [], {}
    for r in routes:
        problems = [p for w_xy, w_graph in worlds for p in check_route(r, w_xy, w_graph)]
        if problems:
            dropped[r.id] = (list(r.encoding), problems)
        else:
            kept.append(r)
    if not kept:
        raise KittiLangError(f"sequence {seq}: none of the {len(routes)} routes found (seed {seed}) is drivable as "
                             f"written ({', '.join(dropped)}); nothing written; try another --seed")
    made_by = {"command": f"kitti-lang annotate --seq {seq} --seed {seed}",
               "road_graph": f"twin {seq}-{twin_key(seq, 10, 0)} (cache_dir()/twins)", "poses": "gt",
               "check": "kitti_lang.replay.drivable.check_route", "dropped": list(dropped)}
    if twin_pose_note(seq):  # 11-21: the twin's poses/NN.txt is SemanticKITTI's SuMa estimate
        made_by.update(poses="semantickitti", note=twin_pose_note(seq))
    return Made(Annotations(seq=seq, made_by=made_by, routes=kept), dropped)


def files_to_check(seq: str | None, file: Path | None) -> list[tuple[str, Path]]:
    """(sequence, file) pairs for ``annotate --check``: ``file`` (its sequence from ``seq`` or the file), else the
    packaged file of ``seq``, else every packaged file."""
    if file is not None:
        import yaml

        raw = yaml.safe_load(file.read_text()) if file.is_file() else None
        name = seq or (raw or {}).get("seq")
        if name is None:
            raise KittiLangError(f"{file}: no such annotation file, or it names no seq")
        return [(str(name), file)]
    seqs = [seq] if seq else sorted(p.stem for p in annotations_dir().glob("*.yaml"))
    return [(q, annotations_dir() / f"{q}.yaml") for q in seqs]


def check_file(seq: str, path: Path) -> tuple[Annotations, list[Problem]]:
    """The annotations of one file and the problems of its routes (empty: all drivable as written)."""
    ann = load_annotations(seq, path)
    return ann, check_annotations(ann)
