"""Every subcommand that prints, run into a pipe whose reader has gone (`robosandbox ... | head -0`), ends quietly
with exit 141, as SIGPIPE would end it: never 2, never a message about the standard output."""

import os
import subprocess

import pytest

CLI = os.environ.get("ROBOSANDBOX_CLI", "")
SOURCE_DIR = os.environ.get("ROBOSANDBOX_SOURCE_DIR") or os.path.dirname(
    os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ASSETS = os.path.join(SOURCE_DIR, "assets")

COMMANDS = {
    "urdf": ["urdf", "toy_arm"],
    "check FILE": ["check", os.path.join(ASSETS, "seven_dof_arm.urdf")],
    "check DIR": ["check", ASSETS],
    "fk": ["fk", "--qpos", "0.1,0.2,0.3"],
    "fk --json": ["fk", "--qpos", "0.1,0.2,0.3", "--json"],
    "fk --symbolic": ["fk", "--symbolic"],
    "jacobian": ["jacobian", "--link", "end_effector", "--qpos", "0.1,0.2,0.3"],
    "velocity": ["velocity", "--link", "end_effector", "--qpos", "0.1,0.2,0.3", "--qvel", "1,0,0"],
    "dynamics": ["dynamics", "--qpos", "0.1,0.2,0.3"],
    "so3": ["so3", "--quat", "1,0,0,0"],
    "sim": ["sim", "--qpos", "0.1,0.2,0.3"],
    "sim --json": ["sim", "--qpos", "0.1,0.2,0.3", "--json"],
    "workspace": ["workspace", "--samples", "200"],
    "run": ["run"],
    "--help": ["--help"],
}


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_a_subcommand_into_a_closed_pipe_exits_141_quietly(name, tmp_path):
    if not CLI:
        pytest.skip("ROBOSANDBOX_CLI is not set (run through ctest)")
    read_end, write_end = os.pipe()
    os.close(read_end)  # the reader has gone before the first byte
    try:
        proc = subprocess.run([CLI, *COMMANDS[name]], stdout=write_end, stderr=subprocess.PIPE, text=True,
                              cwd=tmp_path, timeout=300)
    finally:
        os.close(write_end)
    assert proc.returncode == 141, proc.stderr
    assert "standard output" not in proc.stderr
