"""Opening a recording: find the ``.rrd`` of a replay run, start the rerun viewer on it, or serve it to a
browser through rerun's web viewer (bound to the loopback interface only)."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path
from urllib.parse import quote

from kitti_lang.viz.errors import VizError
from kitti_lang.viz.recording import rerun_cli

LOOPBACK = "127.0.0.1"


def find_recording(target: str | Path) -> Path:
    """``target`` itself when it is an ``.rrd`` file; for a replay run folder (or its ``latest`` link), the
    recording its ``summary.json`` names, else the only ``.rrd`` inside the folder."""
    p = Path(target)
    if p.is_file():
        if p.suffix != ".rrd":
            raise VizError(f"{p}: not a rerun recording (expected a .rrd file or a replay run folder)")
        return p
    if not p.is_dir():
        raise VizError(f"{p}: no such recording or run folder")
    summary = p / "summary.json"
    named = None
    if summary.is_file():
        try:
            named = json.loads(summary.read_text()).get("recording")
        except (OSError, ValueError) as e:
            raise VizError(f"{summary}: cannot read it ({e})") from None
        if named:
            rec = Path(named)
            if rec.is_file():
                return rec
            raise VizError(f"{summary} names the recording {rec}, which does not exist (moved or deleted?)")
    found = sorted(p.glob("*.rrd"))
    if len(found) == 1:
        return found[0]
    if len(found) > 1:
        raise VizError(f"{p}: {len(found)} recordings ({', '.join(f.name for f in found)}); name one of them")
    why = "its summary.json names no recording (the replay ran without --rerun)" if summary.is_file() else \
        "it holds no .rrd file and no summary.json"
    raise VizError(f"{p}: no recording: {why}")


def free_port() -> int:
    """A TCP port free on the loopback interface right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind((LOOPBACK, 0))
        return s.getsockname()[1]


def web_url(web_port: int, grpc_port: int) -> str:
    """The web viewer's address, with the recording's gRPC source in its ``url`` parameter."""
    source = f"rerun+http://{LOOPBACK}:{grpc_port}/proxy"
    return f"http://{LOOPBACK}:{web_port}/?url={quote(source, safe='')}"


def native_command(rrd: Path) -> list[str]:
    """The command that opens ``rrd`` in the native viewer; raises when there is no display to show it on."""
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise VizError(f"no display to open the viewer on (DISPLAY and WAYLAND_DISPLAY are unset); serve {rrd} to "
                       "a browser instead with --web")
    return [rerun_cli(), str(rrd)]


class WebViewer:
    """``rerun RRD --serve-web`` on the loopback interface: the web viewer over HTTP on ``web_port`` and the
    recording over gRPC on ``grpc_port`` (0 = a free port). ``start()`` waits until both listen; ``url`` is
    what to open in a browser; ``stop()`` (or leaving the ``with`` block) ends the server."""

    def __init__(self, rrd: str | Path, web_port: int = 0, grpc_port: int = 0, log_path: str | Path | None = None):
        self.rrd = find_recording(rrd)
        self.web_port = int(web_port) or free_port()
        self.grpc_port = int(grpc_port) or free_port()
        if self.web_port == self.grpc_port:
            raise VizError(f"--port and --grpc-port must differ (both {self.web_port})")
        self.log_path = Path(log_path) if log_path else None
        self.proc: subprocess.Popen | None = None

    @property
    def url(self) -> str:
        return web_url(self.web_port, self.grpc_port)

    def command(self) -> list[str]:
        return [rerun_cli(), str(self.rrd), "--serve-web", "--bind", LOOPBACK, "--web-viewer-port", str(self.web_port),
                "--port", str(self.grpc_port), "--hide-welcome-screen"]

    def start(self, timeout_s: float = 30.0) -> "WebViewer":
        for port in (self.web_port, self.grpc_port):
            if _listening(port):
                raise VizError(f"port {port} on {LOOPBACK} is already in use; pick another with --port / --grpc-port")
        out = open(self.log_path, "w") if self.log_path else subprocess.DEVNULL
        try:
            # its own process group: the venv's `rerun` is a Python wrapper that starts the rerun binary as a
            # child, and stop() must end both
            self.proc = subprocess.Popen(self.command(), stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
        finally:
            if self.log_path:
                out.close()
        deadline = time.monotonic() + timeout_s
        while not (_listening(self.web_port) and _listening(self.grpc_port)):
            if self.proc.poll() is not None:
                raise VizError(f"'rerun --serve-web' exited with code {self.proc.returncode} before serving {self.rrd}"
                               + (f" (its output: {self.log_path})" if self.log_path else ""))
            if time.monotonic() > deadline:
                self.stop()
                raise VizError(f"'rerun --serve-web' did not listen on ports {self.web_port}/{self.grpc_port} "
                               f"within {timeout_s:g} s")
            time.sleep(0.1)
        return self

    def wait(self) -> int:
        """Block until the server exits (Ctrl-C stops it); its exit code."""
        if self.proc is None:
            raise VizError("the web viewer was not started")
        return self.proc.wait()

    def stop(self) -> None:
        """End the server: its whole process group (the wrapper and the rerun binary)."""
        if self.proc is None:
            return
        for sig, wait_s in ((signal.SIGTERM, 10), (signal.SIGKILL, 10)):
            try:
                os.killpg(self.proc.pid, sig)
            except ProcessLookupError:
                break  # the group is gone
            try:
                self.proc.wait(wait_s)
            except subprocess.TimeoutExpired:
                continue
            if not _group_alive(self.proc.pid):
                break
            time.sleep(0.2)
        if self.proc.poll() is None:
            self.proc.wait()

    def __enter__(self) -> "WebViewer":
        return self.start() if self.proc is None else self

    def __exit__(self, *exc) -> None:
        self.stop()


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
        return True
    except ProcessLookupError:
        return False
    except PermissionError:
        return True


def _listening(port: int) -> bool:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.settimeout(0.2)
        return s.connect_ex((LOOPBACK, port)) == 0
