"""`robosandbox replay` stopped by SIGTERM or SIGINT while it draws: it exits 143 or 130 as a signal would end it,
within half a second, and leaves neither the video nor its temporary file."""

import os
import signal
import subprocess
import time

import pytest

CLI = os.environ.get("ROBOSANDBOX_CLI", "")

SCENE = """name: filmed
robot: {urdf: toy_arm}
cases:
  - name: sweep
    trajectory:
      waypoints:
        - {time: 0, q: [0, 0, 0]}
        - {time: 20, q: [3, 1, 0.5]}
    duration: 20
    log_every: 12
"""


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    if not CLI:
        pytest.skip("ROBOSANDBOX_CLI is not set (run through ctest)")
    root = tmp_path_factory.mktemp("replay")
    (root / "filmed.yaml").write_text(SCENE)
    run = subprocess.run([CLI, "run", str(root / "filmed.yaml"), "--out", str(root / "out")], capture_output=True,
                         text=True)
    assert run.returncode == 0, run.stderr
    return root / "out" / "filmed"


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_a_stopped_replay_leaves_nothing_and_exits_as_the_signal_would(folder, tmp_path, sig):
    video = tmp_path / "sweep.mp4"
    proc = subprocess.Popen([CLI, "replay", str(folder), "--video", str(video), "--fps", "120"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(1.5)  # well into the 2,400 frames
    assert proc.poll() is None, "the replay ended before it could be stopped"
    sent = time.monotonic()
    proc.send_signal(sig)
    proc.wait(timeout=30)
    assert time.monotonic() - sent < 0.5
    assert proc.returncode == 128 + sig
    assert os.listdir(tmp_path) == []
