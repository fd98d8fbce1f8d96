"""Smoke check of `kitti-lang view --web` in a real browser: headless Chromium opens rerun's web viewer
serving a short recording, and the page must render it.

    python benchmarks/browser_smoke.py [--rrd FILE_OR_RUN_DIR] [--out outputs/browser/web-viewer.png]

Without --rrd it writes a short recording first (4 steps of the replay logger on a straight road). The
browser is driven over the DevTools protocol on a pipe (no extra Python package), waits until the viewer has
drawn the recording's BEV (its road colour on screen) and saves the screenshot. Checks, printed as a table:
the page has a canvas; the screenshot is not blank (many colours, no colour covering almost all of it); the
BEV's road colour covers a visible area (the recording's data was drawn, not only the viewer's frame).
Exit code 1 when a check fails. Skipped (exit 0, with the reason) when no Chromium is installed: install the
Debian package with `apt-get install -y chromium`. Takes 30-120 s on 2 cores (software WebGL).
"""

from __future__ import annotations

import argparse
import base64
import fcntl
import json
import os
import select
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")


def find_browser() -> str | None:
    for name in BROWSERS:
        path = shutil.which(name)
        if path:
            return path
    return None


class DevTools:
    """Chromium with ``--remote-debugging-pipe``: commands on fd 3, replies on fd 4, NUL-separated JSON."""

    def __init__(self, browser: str, profile: Path, width: int, height: int, log_path: Path):
        def high(fd: int) -> int:  # out of the way of fds 3 and 4, which the child needs
            new = fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 10)
            os.close(fd)
            return new

        r_cmd, self._w_cmd = map(high, os.pipe())
        self._r_ev, w_ev = map(high, os.pipe())

        def child_fds():
            os.dup2(r_cmd, 3)
            os.dup2(w_ev, 4)

        args = [browser, "--headless=new", "--no-sandbox", "--remote-debugging-pipe", "--use-angle=swiftshader",
                "--enable-unsafe-swiftshader", "--no-first-run", "--disable-extensions", f"--user-data-dir={profile}",
                f"--window-size={width},{height}", "about:blank"]
        self._log = open(log_path, "w")
        self.proc = subprocess.Popen(args, preexec_fn=child_fds, close_fds=False, stdout=self._log,
                                     stderr=subprocess.STDOUT)
        os.close(r_cmd)
        os.close(w_ev)
        self._buf = b""
        self._id = 0

    def call(self, method: str, params: dict | None = None, session: str | None = None, timeout_s: float = 60.0):
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self._w_cmd, json.dumps(msg).encode() + b"\0")
        deadline = time.monotonic() + timeout_s
        while True:
            while b"\0" in self._buf:
                raw, self._buf = self._buf.split(b"\0", 1)
                reply = json.loads(raw)
                if reply.get("id") == self._id:
                    if "error" in reply:
                        raise RuntimeError(f"{method}: {reply['error']}")
                    return reply.get("result", {})
            ready, _, _ = select.select([self._r_ev], [], [], max(0.0, deadline - time.monotonic()))
            if not ready:
                raise TimeoutError(f"{method}: no reply from the browser in {timeout_s:g} s")
            chunk = os.read(self._r_ev, 1 << 20)
            if not chunk:
                raise RuntimeError(f"{method}: the browser closed the DevTools pipe")
            self._buf += chunk

    def close(self) -> None:
        try:
            self.call("Browser.close", timeout_s=10)
        except Exception:
            pass
        try:
            self.proc.wait(15)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self._log.close()


def short_recording(path: Path) -> Path:
    """Four steps of the replay logger on the straight-road scenario (what tests/test_viz.py logs)."""
    from kitti_lang.bev import BevSpec
    from kitti_lang.frames import ego2world_points_2d
    from kitti_lang.planning import advance_along, plan
    from kitti_lang.viz import RerunLogger

    import _checkout  # noqa: F401 - the checkout's root on sys.path, for tests.fixtures
    from tests.fixtures import planning_scenarios as S

    bev = S.straight()
    xy = BevSpec().cell_centres_ego().reshape(-1, 2)
    with RerunLogger(path, app_id="kitti-lang-browser-smoke", recording_id="browser-smoke") as log:
        log.log_map(np.column_stack([xy, np.full(len(xy), -1.73)]), np.where(bev.ravel() == 2, 40, 0))
        gt = np.column_stack([np.linspace(0, 30, 31), np.zeros(31)])
        log.log_route(gt, "smoke", np.array([[12.0, 0.0], [30.0, 0.0]]))
        log.begin_route(1, "smoke", "Go straight on.", ["NL"])
        pose, poses = (0.0, 0.0, 0.0), [(0.0, 0.0)]
        for step in range(1, 5):
            r = plan(bev, np.array([18.0, 0.5]))
            log.log_step(step, pose, bev, np.array([18.0, 0.5]), r.path, "NL",
                         {"step": step, "route_step": step, "tokens_consumed": 0, "plan_ms": r.ms,
                          "dist_to_route_m": 0.1, "gt_waypoints_passed": 0})
            dx, dy, _ = advance_along(r.path, 2.0)
            (wx, wy), = ego2world_points_2d(np.array([[dx, dy]]), *pose)
            pose = (float(wx), float(wy), 0.0)
            poses.append(pose[:2])
            log.log_trajectory(np.array(poses))
        log.end_route(4, "smoke", False, "step limit", pose)
    return path


def analyse(png: Path, road_rgb: tuple[int, int, int]) -> dict:
    import cv2

    img = cv2.imread(str(png), cv2.IMREAD_COLOR)
    if img is None:
        raise RuntimeError(f"{png}: not a readable PNG")
    rgb = img[:, :, ::-1].reshape(-1, 3).astype(np.int32)
    keys = (rgb[:, 0] << 16) | (rgb[:, 1] << 8) | rgb[:, 2]
    _, counts = np.unique(keys, return_counts=True)
    road = np.abs(rgb - np.array(road_rgb)).max(1) <= 12
    return {"pixels": len(rgb), "colours": len(counts), "top_colour_share": float(counts.max() / len(rgb)),
            "road_pixels": int(road.sum())}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rrd", help="recording or replay run folder (default: write a short recording)")
    ap.add_argument("--out", default="outputs/browser/web-viewer.png", help="where to save the screenshot")
    ap.add_argument("--timeout", type=float, default=150.0, help="seconds to wait for the viewer to draw")
    ap.add_argument("--size", default="1600x900", help="browser window, WIDTHxHEIGHT")
    args = ap.parse_args()

    browser = find_browser()
    if browser is None:
        print(f"SKIP: no Chromium found (looked for {', '.join(BROWSERS)} on PATH); install it with "
              "`apt-get install -y chromium` to run this check")
        return 0
    from kitti_lang.viz import WebViewer, annotation_classes
    from kitti_lang.viz.recording import BEV_CLASS_OFFSET

    road_rgb = next(rgb for cid, _, rgb in annotation_classes() if cid == BEV_CLASS_OFFSET + 2)
    width, height = (int(v) for v in args.size.lower().split("x"))
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix="kitti-lang-browser-"))
    rrd = Path(args.rrd) if args.rrd else short_recording(work / "smoke.rrd")
    t0 = time.monotonic()
    checks: list[tuple[str, bool, str]] = []
    with WebViewer(rrd, log_path=work / "rerun-serve.log") as server:
        print(f"# {browser}; web viewer {server.url}; recording {server.rrd}")
        dev = DevTools(browser, work / "profile", width, height, work / "chromium.log")
        try:
            target = dev.call("Target.createTarget", {"url": server.url})["targetId"]
            session = dev.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
            dev.call("Emulation.setDeviceMetricsOverride", {"width": width, "height": height, "deviceScaleFactor": 1,
                                                            "mobile": False}, session=session)
            stats, deadline = None, time.monotonic() + args.timeout
            while True:
                time.sleep(5.0)
                shot = dev.call("Page.captureScreenshot", {"format": "png"}, session=session, timeout_s=120)
                out.write_bytes(base64.b64decode(shot["data"]))
                stats = analyse(out, road_rgb)
                if stats["road_pixels"] > 2000 or time.monotonic() > deadline:
                    break
            canvases = dev.call("Runtime.evaluate", {"expression": "JSON.stringify([...document.querySelectorAll("
                                                     "'canvas')].map(c => [c.width, c.height]))",
                                                     "returnByValue": True}, session=session)["result"]["value"]
        finally:
            dev.close()
    sizes = json.loads(canvases)
    big = [s for s in sizes if s[0] * s[1] >= 0.5 * width * height]
    checks.append(("page has a canvas covering half the window", bool(big), f"canvases {sizes}"))
    checks.append(("screenshot not blank", stats["colours"] >= 50 and stats["top_colour_share"] < 0.9,
                   f"{stats['colours']} colours, top colour {100 * stats['top_colour_share']:.0f} %"))
    checks.append(("recording drawn (BEV road colour on screen)", stats["road_pixels"] > 2000,
                   f"{stats['road_pixels']} px of {road_rgb}"))
    print(f"{'check':48s} {'ok':4s} detail")
    for name, ok, detail in checks:
        print(f"{name:48s} {'yes' if ok else 'NO':4s} {detail}")
    print(f"# screenshot {out} after {time.monotonic() - t0:.0f} s; browser/server logs in {work}")
    return 0 if all(ok for _, ok, _ in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
