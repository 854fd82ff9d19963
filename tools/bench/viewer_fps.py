#!/usr/bin/env python3
"""The frame rate of `robosandbox view`'s player in headless Chromium, in real time.

Runs a scene with one 10 s case of the toy arm, writes its viewer page, opens it in Debian's Chromium (headless,
software WebGL through SwiftShader) with ?frames=N, and reads back the timing the page itself reports (<pre
id="frames">: the intervals between frames on the page's clock and each frame's update-and-draw time), through
the DevTools protocol on a pipe. Prints the median interval, the frame rate and the 95th percentile; exits 1 when
the median frame rate is below the target (60 fps: the display rate headless Chromium draws at).

    python3 tools/bench/viewer_fps.py [--cli build/tools/robosandbox] [--frames 600] [--size 1280x720]
"""
import argparse
import contextlib
import json
import os
import subprocess
import sys
import tempfile
import time

SCENE = """name: play
robot: {urdf: toy_arm}
world: {ground: {height: 0}}
cases:
  - {name: sweep, drive: [1.2, 0.5, 0.4], duration: 10.0, log_every: 8}
"""


class DevTools:
    """The DevTools protocol over --remote-debugging-pipe: JSON messages ended by a NUL byte."""

    def __init__(self, write_fd, read_fd):
        self.write_fd, self.read_fd, self.buffer, self.next_id = write_fd, read_fd, b"", 0

    def call(self, method, params=None, session=None, timeout=30.0):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.write_fd, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            while b"\0" not in self.buffer:
                if time.monotonic() > deadline:
                    raise TimeoutError(f"no answer to {method} in {timeout} s")
                chunk = os.read(self.read_fd, 1 << 16)
                if not chunk:
                    raise RuntimeError(f"Chromium closed its pipe during {method}")
                self.buffer += chunk
            raw, self.buffer = self.buffer.split(b"\0", 1)
            reply = json.loads(raw)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})


def place_fds(read_end, write_end):
    """In the child: Chromium reads commands from fd 3 and writes its answers to fd 4."""
    high_r, high_w = os.dup(read_end), os.dup(write_end)  # above 4 both, so that neither is overwritten
    os.dup2(high_r, 3)
    os.dup2(high_w, 4)


@contextlib.contextmanager
def chromium_page(chromium, url, width, height, profile):
    """Debian's Chromium, headless with software WebGL, at `url` in a window of width x height pixels: yields the
    DevTools connection and the page's session; closes the browser (kills it if it hangs) on the way out."""
    to_r, to_w = os.pipe()
    from_r, from_w = os.pipe()
    browser = subprocess.Popen(
        [chromium, "--headless=new", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
         f"--window-size={width},{height}", "--remote-debugging-pipe", f"--user-data-dir={profile}", "about:blank"],
        pass_fds=(3, 4), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        preexec_fn=lambda: place_fds(to_r, from_w))
    os.close(to_r)
    os.close(from_w)
    dt = DevTools(to_w, from_r)
    try:
        target = dt.call("Target.createTarget", {"url": url})["targetId"]
        yield dt, dt.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    finally:
        try:
            dt.call("Browser.close", timeout=10)
        except (OSError, RuntimeError, TimeoutError):
            pass
        try:
            browser.wait(timeout=10)
        except subprocess.TimeoutExpired:
            browser.kill()
        os.close(to_w)
        os.close(from_r)


def percentile(values, p):
    s = sorted(values)
    return s[min(len(s) - 1, int(p / 100 * len(s)))]


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", default=os.path.join(root, "build", "tools", "robosandbox"))
    ap.add_argument("--chromium", default="/usr/bin/chromium")
    ap.add_argument("--frames", type=int, default=600, help="frames to time (600: the 10 s case at 60 fps)")
    ap.add_argument("--size", default="1280x720", help="the window, WIDTHxHEIGHT pixels")
    ap.add_argument("--target-fps", type=float, default=60.0, help="0: check the page's report only")
    ap.add_argument("--aa", choices=("auto", "on", "off"), default="auto",
                    help="multisampling: the page's choice (off on a software rasterizer), or forced")
    args = ap.parse_args()
    for path, what in ((args.cli, "--cli"), (args.chromium, "--chromium")):
        if not os.access(path, os.X_OK):
            sys.exit(f"viewer_fps.py: {what} {path}: not an executable (build the project; install_deps.sh --tests)")
    width, height = (int(v) for v in args.size.lower().split("x"))

    with tempfile.TemporaryDirectory() as work:
        with open(os.path.join(work, "play.yaml"), "w") as f:
            f.write(SCENE)
        out = os.path.join(work, "out")
        subprocess.run([args.cli, "run", os.path.join(work, "play.yaml"), "--out", out], check=True,
                       stdout=subprocess.DEVNULL, cwd=work)
        page = os.path.join(work, "play.html")
        subprocess.run([args.cli, "view", os.path.join(out, "play"), "--case", "sweep", "-o", page], check=True,
                       stdout=subprocess.DEVNULL, cwd=work)

        url = f"file://{page}?frames={args.frames}" + ("" if args.aa == "auto" else f"&aa={int(args.aa == 'on')}")
        with chromium_page(args.chromium, url, width, height, os.path.join(work, "profile")) as (dt, session):
            deadline = time.monotonic() + 60 + args.frames / 10
            report = ""
            while not report:
                if time.monotonic() > deadline:
                    sys.exit("viewer_fps.py: the page reported no frame timing in time")
                time.sleep(0.5)
                result = dt.call("Runtime.evaluate", {
                    "expression": "(document.getElementById('frames') || {}).textContent || ''",
                    "returnByValue": True}, session=session)
                report = result.get("result", {}).get("value", "")

    frames = json.loads(report)
    intervals, costs = frames["intervals_ms"], frames["costs_ms"]
    # the report itself: one draw time per frame, one interval between each two, all of them real times
    problems = []
    if frames["frames"] != args.frames or len(costs) != args.frames or len(intervals) != args.frames - 1:
        problems.append(f"expected {args.frames} frames, got a report of {frames['frames']} with {len(costs)} draw "
                        f"times and {len(intervals)} intervals")
    if not all(v > 0 for v in intervals) or not all(v >= 0 for v in costs):
        problems.append("an interval that is not positive or a negative draw time")
    if args.aa != "auto" and frames["antialias"] != (args.aa == "on"):
        problems.append(f"multisampling {'on' if frames['antialias'] else 'off'}, asked for {args.aa}")
    if problems:
        sys.exit("viewer_fps.py: the page's frame report is wrong: " + "; ".join(problems))
    fps = 1000.0 / frames["median_interval_ms"]
    print(f"viewer of a 10 s case of the toy arm, {width}x{height}, headless Chromium (SwiftShader), {len(costs)} frames, "
          f"multisampling {'on' if frames['antialias'] else 'off'}:")
    print(f"  frame interval: median {frames['median_interval_ms']:.2f} ms, 95th percentile "
          f"{percentile(intervals, 95):.2f} ms; mean rate {frames['fps']:.1f} fps")
    print(f"  update and draw on the page's thread: median {frames['median_cost_ms']:.2f} ms, 95th percentile "
          f"{percentile(costs, 95):.2f} ms")
    if args.target_fps <= 0:
        return 0
    ok = fps >= args.target_fps * 0.97  # the display clock's own jitter: 60 Hz is 16.67 ms
    print(f"  median frame rate {fps:.1f} fps (target >= {args.target_fps:g} fps) {'met' if ok else 'MISSED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
