"""`kitti-lang twin` and `kitti-lang town`: build synthetic sequences in KITTI layout."""

from __future__ import annotations

from pathlib import Path

import typer

from kitti_lang.cli.common import address_option, console, executor_option, parse_frames, progress_bar

PROFILE_HELP = ("Realism profile: clean (the synth-1 worlds), kitti (KITTI-like streets and sensor) or kitti-random "
                "(kitti, parameters drawn per world). Default: $KITTI_LANG_PROFILE, else sequences.yaml twin_profile (twins: "
                "kitti), else synthetic_profile (towns: clean).")


def _summary(rep) -> None:
    g = rep.graph
    sec = rep.seconds
    mn, med, mx = rep.points_per_scan
    console.print(f"[bold]{rep.kind} {rep.seq}[/bold] written to {rep.root} (realism profile {rep.profile})")
    console.print(f"frames        {rep.n_frames} (times, poses), scans for {len(rep.frames_written)} "
                  f"(frames {rep.frames_written[0]}..{rep.frames_written[-1]})")
    console.print(f"points/scan   min {mn:,}  median {med:,}  max {mx:,}")
    console.print(f"road graph    {g['junctions']} junctions ({g['junctions_4way']} 4-way, {g['junctions_T']} T), "
                  f"{g['traffic_lights']} with traffic lights, {g['roads']} roads, {g['road_length_m']:.0f} m of road")
    rate = f" ({len(rep.frames_written) / max(sec['simulate'], 1e-9):.0f} scans/s)" if len(rep.frames_written) >= 20 else ""
    console.print(f"time          graph {sec['graph']:.1f} s, world {sec['world']:.1f} s, scans {sec['scans']:.1f} s{rate}")
    console.print("files:")
    for f in rep.files:
        console.print(f"  {f}")


def _several(names: list[str], fn, jobs_args: list, jobs: int, executor: str, address: str | None, what: str) -> None:
    from kitti_lang.eval.builds import build_sequences

    with progress_bar() as prog:
        reps = build_sequences(fn, jobs_args, jobs, executor, address, prog, what)
    for rep in reps:
        _summary(rep)
    console.print(f"built {len(reps)} {what}: {', '.join(names)}")


def _sl(sl: slice | None):
    return None if sl is None else (sl.start, sl.stop, sl.step)


def twin(
    seq: str = typer.Option(..., "--seq", "-s", help="KITTI sequence 00-21 (the twin follows its ground-truth drive; "
                            "11-21: SemanticKITTI's SuMa poses, not ground truth); several: 11,12 or all."),
    out: Path = typer.Option(..., "--out", help="Data root to write (KITTI layout: OUT/sequences/NN, OUT/poses/NN.txt)."),
    frames: str = typer.Option("::10", "--frames", help="Frames to simulate scans for, A:B[:STEP] (B exclusive)."),
    seed: int = typer.Option(0, "--seed", help="Seed for side streets, traffic lights and scenery."),
    profile: str = typer.Option(None, "--profile", help=PROFILE_HELP),
    jobs: int = typer.Option(1, "--jobs", help="With several --seq: twins built at once (processes or Ray tasks)."),
    executor: str = executor_option(),
    address: str = address_option(),
) -> None:
    """Build the digital twin of a KITTI sequence: a world whose roads follow its real trajectory,
    scanned by a simulated HDL-64E at the real poses with the real calibration.

    poses/NN.txt, times.txt and calib.txt are the real KITTI files; scans and SemanticKITTI labels are
    simulated; roadgraph.json is the world's ground-truth road graph (for labels and metrics only).

    Example: kitti-lang twin --seq 00 --out outputs/twins --frames 0:500:10 --profile kitti
    """
    sl = parse_frames(frames)
    from kitti_lang.eval.parallel import check_executor
    from kitti_lang.synth.build import TWIN_SEQUENCES, build_twin

    check_executor(executor, address)
    seqs = list(TWIN_SEQUENCES) if seq.strip() == "all" else [s.strip() for s in seq.split(",") if s.strip()]
    seqs = [f"{int(s):02d}" if s.isdigit() else s for s in seqs]
    _claim(out, seqs)
    if len(seqs) > 1 or executor == "ray":
        from kitti_lang.eval.builds import twin_job

        one = 1 if jobs > 1 or executor == "ray" else None  # beside other builds: one process each
        _several(seqs, twin_job, [(s, str(out.resolve()), _sl(sl), seed, one, profile) for s in seqs], jobs,
                 executor, address, "twins")
        return
    seq = seqs[0]
    with progress_bar() as prog:
        rep = build_twin(seq, out, sl, seed, prog, profile=profile)
    _summary(rep)

def town(
    out: Path = typer.Option(..., "--out", help="Data root to write (KITTI layout: OUT/sequences/NAME, OUT/poses/NAME.txt)."),
    name: str = typer.Option(None, "--name", help="A town from sequences.yaml (town1: training, town2: held out); "
                             "several: town1,town1-seed7."),
    seed: int = typer.Option(None, "--seed", help="Build a town from this seed instead (sequence folder seedS)."),
    size: float = typer.Option(None, "--size", help="Town size in metres (default: sequences.yaml, or 300 for --seed)."),
    traffic_light_share: float = typer.Option(None, "--traffic-light-share", help="Share of junctions with traffic lights (0-1)."),
    frames: str = typer.Option("::10", "--frames", help="Frames of the drive to simulate scans for, A:B[:STEP]."),
    profile: str = typer.Option(None, "--profile", help=PROFILE_HELP),
    jobs: int = typer.Option(1, "--jobs", help="With several --name: towns built at once (processes or Ray tasks)."),
    executor: str = executor_option(),
    address: str = address_option(),
) -> None:
    """Build a procedural town and a drive that covers all its roads, in KITTI layout.

    Example: kitti-lang town --name town1 --out outputs/towns
    """
    from kitti_lang.errors import ConfigError
    from kitti_lang.eval.parallel import check_executor
    from kitti_lang.synth.build import build_town

    if (name is None) == (seed is None):
        raise ConfigError("give exactly one of --name (a town in sequences.yaml) or --seed")
    sl = parse_frames(frames)
    check_executor(executor, address)
    names = [n.strip() for n in (name or "").split(",") if n.strip()]
    if len(names) > 1 or (names and executor == "ray"):
        if size is not None or traffic_light_share is not None:
            raise ConfigError("--size and --traffic-light-share apply to one town; give one --name or --seed")
        _several_towns(names, out, sl, jobs, executor, address, profile)
        return
    name, st = _town(name, seed, size, traffic_light_share, out)
    with progress_bar() as prog:
        rep = build_town(name, out, st, sl, prog, profile=profile)
    _summary(rep)


def _claim(out: Path, names: list[str]) -> None:
    from kitti_lang.safeio import check_output_dir
    from kitti_lang.synth.writer import claim_output

    for n in names:
        claim_output(out, n)  # refuses data we did not write, first
    check_output_dir(out, "--out")


def _several_towns(names: list[str], out: Path, sl, jobs: int, executor: str, address: str | None, profile) -> None:
    from kitti_lang.eval.builds import town_job
    from kitti_lang.synth.build import _town_settings

    _claim(out, names)
    one = 1 if jobs > 1 or executor == "ray" else None
    _several(names, town_job, [(n, str(out.resolve()), _town_settings(n), _sl(sl), one, profile) for n in names],
             jobs, executor, address, "towns")


def _town(name: str | None, seed: int | None, size, traffic_light_share, out: Path):
    """(name, TownSettings) of one town: ``--name`` from sequences.yaml or ``--seed``, with --size and
    --traffic-light-share applied; claims its folder under ``out``."""
    from pydantic import ValidationError

    from kitti_lang.errors import ConfigError
    from kitti_lang.synth.build import _town_settings
    from kitti_lang.synth.town import TownSettings

    if name is not None:
        st = _town_settings(name)
    else:
        st = TownSettings(seed=seed)
        name = f"seed{seed}"
    _claim(out, [name])
    upd = {k: v for k, v in (("size_m", size), ("traffic_light_share", traffic_light_share)) if v is not None}
    if upd:
        try:
            st = TownSettings(**{**st.model_dump(), **upd})
        except ValidationError as e:
            err = e.errors()[0]
            field = str(err["loc"][0]) if err["loc"] else ""
            opt = {"size_m": "--size", "traffic_light_share": "--traffic-light-share"}.get(field, field)
            raise ConfigError(f"{opt} {upd.get(field, '')}: {err['msg']}") from None
    return name, st


def register(app: typer.Typer) -> None:
    app.command()(twin)
    app.command()(town)
