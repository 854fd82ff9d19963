"""A rerun into a scene's finished folder stopped by SIGTERM or SIGINT: the run exits 143 or 130, and the folder
holds exactly what the earlier run left (its summary, logs, snapshots and plots), byte for byte."""

import os
import signal
import subprocess
import time

import pytest

CLI = os.environ.get("ROBOSANDBOX_CLI", "")

SCENE = """name: rerun
robot: {urdf: toy_arm}
cases:
  - {name: first, drive: [1.0, -0.5, 0.4], duration: 2.0, log_every: 12, snapshots: {at_end: true}}
  - {name: second, set: [0.3, 0.2, 0.1], duration: 3000.0, log_every: 2400}
cameras:
  - {name: side, position: [7, -6, 4.5], look_at: [0, 0, 1.2], width: 160, height: 120}
output: {joint_states: true, images: true}
"""


def tree(folder):
    out = {}
    for at, dirs, names in os.walk(folder):
        for d in dirs:
            out[os.path.relpath(os.path.join(at, d), folder)] = b"<folder>"
        for n in names:
            with open(os.path.join(at, n), "rb") as f:
                out[os.path.relpath(os.path.join(at, n), folder)] = f.read()
    return out


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_a_stopped_rerun_leaves_the_earlier_results_whole(tmp_path, sig):
    if not CLI:
        pytest.skip("ROBOSANDBOX_CLI is not set (run through ctest)")
    scene = tmp_path / "rerun.yaml"
    scene.write_text(SCENE)
    out = tmp_path / "out"
    first = subprocess.run([CLI, "run", str(scene), "--out", str(out)], capture_output=True, text=True)
    assert first.returncode == 0, first.stderr
    before = tree(out / "rerun")
    assert "summary.json" in before and any(name.endswith(".png") for name in before)
    proc = subprocess.Popen([CLI, "run", str(scene), "--out", str(out)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    # stopped once it writes (a temporary file or folder appears), well before the second case's 720,000 steps end
    deadline = time.monotonic() + 20
    while not any(".tmp." in name for name in os.listdir(out / "rerun")) and time.monotonic() < deadline:
        time.sleep(0.01)
    time.sleep(0.3)
    assert proc.poll() is None, "the rerun ended before it could be stopped"
    proc.send_signal(sig)
    proc.wait(timeout=30)
    assert proc.returncode == 128 + sig
    assert tree(out / "rerun") == before
