"""`kitti-lang view`: open a replay's rerun recording in the viewer, or serve it to a browser."""

from __future__ import annotations

import signal
import subprocess
from pathlib import Path

import typer

from kitti_lang.cli.common import console


def view(
    target: Path = typer.Argument(..., help="A recording (.rrd), or a replay run folder such as "
                                  "outputs/replay/latest (its summary.json names the recording)."),
    web: bool = typer.Option(False, "--web", help="Serve the recording through rerun's web viewer on "
                             "127.0.0.1 and print the URL to open in a browser, instead of opening the "
                             "native viewer. Ctrl-C stops the server."),
    port: int = typer.Option(9090, "--port", min=0, max=65535, help="With --web: HTTP port of the web viewer "
                             "(0: a free port)."),
    grpc_port: int = typer.Option(9876, "--grpc-port", min=0, max=65535, help="With --web: port the recording "
                                  "is streamed from (0: a free port)."),
) -> None:
    """Open a replay recording (written by `kitti-lang replay --rerun FILE.rrd`): the 3D world with every
    route (the running one highlighted), the BEV the network saw, the instruction, the token pointer,
    the events (pointer, failed plans, outcome) and the per-step metrics.

    Examples: kitti-lang view outputs/replay/latest;  kitti-lang view replay-00.rrd --web --port 0
    """
    from kitti_lang.viz.viewer import WebViewer, find_recording, native_command

    rrd = find_recording(target)
    if not web:
        cmd = native_command(rrd)
        console.print(f"opening {rrd} in the rerun viewer")
        raise typer.Exit(subprocess.call(cmd))
    def interrupted(signum, frame):
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, interrupted)  # `kill` / `timeout` stop the server as Ctrl-C does
    server = WebViewer(rrd, web_port=port, grpc_port=grpc_port).start()
    try:
        console.print(f"serving {rrd} on 127.0.0.1 only; open in a browser:", highlight=False)
        print(server.url, flush=True)  # alone on its line, unwrapped, for copying and for scripts
        console.print("Ctrl-C stops the server", highlight=False)
        code = server.wait()
    except KeyboardInterrupt:
        code = 0
    finally:
        server.stop()
    raise typer.Exit(code)


def register(app: typer.Typer) -> None:
    app.command()(view)
