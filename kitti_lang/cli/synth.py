"""`kitti-lang twin` and `kitti-lang town`: build synthetic sequences in KITTI layout."""

from __future__ import annotations

from pathlib import Path

import typer

from kitti_lang.cli.common import console, parse_frames, progress_bar

PROFILE_HELP = ("Realism profile: clean (the synth-1 worlds), kitti (KITTI-like streets and sensor) or kitti-random "
                "(kitti, parameters drawn per world). Default: $KITTI_LANG_PROFILE, else sequences.yaml synthetic_profile.")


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


def register(app: typer.Typer) -> None:
    @app.command()
    def twin(
        seq: str = typer.Option(..., "--seq", "-s", help="KITTI sequence 00-10 (the twin follows its ground-truth drive)."),
        out: Path = typer.Option(..., "--out", help="Data root to write (KITTI layout: OUT/sequences/NN, OUT/poses/NN.txt)."),
        frames: str = typer.Option("::10", "--frames", help="Frames to simulate scans for, A:B[:STEP] (B exclusive)."),
        seed: int = typer.Option(0, "--seed", help="Seed for side streets, traffic lights and scenery."),
        profile: str = typer.Option(None, "--profile", help=PROFILE_HELP),
    ) -> None:
        """Build the digital twin of a KITTI sequence: a world whose roads follow its real trajectory,
        scanned by a simulated HDL-64E at the real poses with the real calibration.

        poses/NN.txt, times.txt and calib.txt are the real KITTI files; scans and SemanticKITTI labels are
        simulated; roadgraph.json is the world's ground-truth road graph (for labels and metrics only).

        Example: kitti-lang twin --seq 00 --out outputs/twins --frames 0:500:10 --profile kitti
        """
        sl = parse_frames(frames)
        from kitti_lang.safeio import check_output_dir
        from kitti_lang.synth.build import build_twin
        from kitti_lang.synth.writer import claim_output

        claim_output(out, f"{int(seq):02d}" if seq.isdigit() else seq)  # refuses data we did not write, first
        check_output_dir(out, "--out")

        with progress_bar() as prog:
            rep = build_twin(seq, out, sl, seed, prog, profile=profile)
        _summary(rep)

    @app.command()
    def town(
        out: Path = typer.Option(..., "--out", help="Data root to write (KITTI layout: OUT/sequences/NAME, OUT/poses/NAME.txt)."),
        name: str = typer.Option(None, "--name", help="A town from sequences.yaml (town1: training, town2: held out)."),
        seed: int = typer.Option(None, "--seed", help="Build a town from this seed instead (sequence folder seedS)."),
        size: float = typer.Option(None, "--size", help="Town size in metres (default: sequences.yaml, or 300 for --seed)."),
        traffic_light_share: float = typer.Option(None, "--traffic-light-share", help="Share of junctions with traffic lights (0-1)."),
        frames: str = typer.Option("::10", "--frames", help="Frames of the drive to simulate scans for, A:B[:STEP]."),
        profile: str = typer.Option(None, "--profile", help=PROFILE_HELP),
    ) -> None:
        """Build a procedural town and a drive that covers all its roads, in KITTI layout.

        Example: kitti-lang town --name town1 --out outputs/towns
        """
        from kitti_lang.errors import ConfigError

        if (name is None) == (seed is None):
            raise ConfigError("give exactly one of --name (a town in sequences.yaml) or --seed")
        sl = parse_frames(frames)
        from kitti_lang.synth.build import _town_settings, build_town
        from kitti_lang.synth.town import TownSettings

        if name is not None:
            st = _town_settings(name)
        else:
            st = TownSettings(seed=seed)
            name = f"seed{seed}"
        from kitti_lang.safeio import check_output_dir
        from kitti_lang.synth.writer import claim_output

        claim_output(out, name)  # refuses data we did not write, first
        check_output_dir(out, "--out")
        upd = {k: v for k, v in (("size_m", size), ("traffic_light_share", traffic_light_share)) if v is not None}
        if upd:
            from pydantic import ValidationError

            try:
                st = TownSettings(**{**st.model_dump(), **upd})
            except ValidationError as e:
                err = e.errors()[0]
                field = str(err["loc"][0]) if err["loc"] else ""
                opt = {"size_m": "--size", "traffic_light_share": "--traffic-light-share"}.get(field, field)
                raise ConfigError(f"{opt} {upd.get(field, '')}: {err['msg']}") from None
        with progress_bar() as prog:
            rep = build_town(name, out, st, sl, prog, profile=profile)
        _summary(rep)
