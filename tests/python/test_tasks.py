"""Tasks from Python: the list, a task's parameters, and a batch of seeds whose report is the CLI's."""
import json
import os

import pytest

import robosandbox as rs

ROBOTS = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "robots")
PANDA = os.path.join(ROBOTS, "example-robot-data", "robots", "panda_description", "urdf", "panda.urdf")


def test_the_tasks_and_their_parameters_are_listed_with_units():
    assert rs.task_names() == ["pick_cube", "stack_cube", "peg_insertion"]
    p = rs.task_params("pick_cube")
    assert p["cube_half_size"]["value"] == 0.02 and p["cube_half_size"]["unit"] == "m"
    with pytest.raises(ValueError, match="task: no task 'pick'"):
        rs.task_params("pick")


@pytest.mark.skipif(not os.path.exists(PANDA), reason="no panda under ../shared/robots")
def test_run_task_returns_the_report_it_writes(tmp_path, cli):
    panda = rs.load_urdf(PANDA, package_paths=[ROBOTS])
    report = rs.run_task("pick_cube", panda, seed_begin=2, seed_end=4, params={"cube_mass": 0.2},
                         out=str(tmp_path / "py"), jobs=2)
    assert report["episodes"] == 2 and report["successes"] == 2 and report["params"]["cube_mass"] == 0.2
    with open(tmp_path / "py" / "pick_cube" / "report.json") as f:
        assert json.load(f) == report
    r = cli("task", "pick_cube", "--seeds", "2:4", "--param", "cube_mass=0.2", "--out", str(tmp_path / "cli"))
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "cli" / "pick_cube" / "report.json") as f:
        assert json.load(f) == report  # the same episodes from Python as from the command line
    with pytest.raises(ValueError, match="--param cube_mass=0: expected 0.001 to 2 kg, got 0"):
        rs.run_task("pick_cube", panda, params={"cube_mass": 0}, out=str(tmp_path / "bad"))


@pytest.mark.skipif(not os.path.exists(PANDA), reason="no panda under ../shared/robots")
def test_run_task_logs_episodes_as_the_command_line_does(tmp_path, cli):
    panda = rs.load_urdf(PANDA, package_paths=[ROBOTS])
    rs.run_task("stack_cube", panda, seed_begin=0, seed_end=1, out=str(tmp_path / "py"), log=True, fps=10)
    r = cli("task", "stack_cube", "--seeds", "0:1", "--log", "--fps", "10", "--out", str(tmp_path / "cli"))
    assert r.returncode == 0, r.stderr
    for name in ("poses.csv", "joints.csv", "contacts.csv", "summary.json"):
        with open(tmp_path / "py" / "stack_cube" / "0" / name, "rb") as a, \
                open(tmp_path / "cli" / "stack_cube" / "0" / name, "rb") as b:
            assert a.read() == b.read(), name
    with open(tmp_path / "py" / "stack_cube" / "0" / "summary.json") as f:
        summary = json.load(f)
    assert summary["robot"] == os.path.abspath(PANDA) and summary["log_every"] == 24
    built = rs.toy_arm()
    with pytest.raises(ValueError, match="log: the episodes' summaries name the robot's URDF file"):
        rs.run_task("pick_cube", built, out=str(tmp_path / "bad"), log=True)
