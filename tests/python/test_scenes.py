"""Scenes from Python: loading with the CLI's errors, batches, and their logs read back into numpy."""

import json
import os

import numpy as np
import pytest

import robosandbox as rs

SCENE = """name: py_scene
robot:
  urdf: toy_arm
cases:
  - name: hold
    set: [0.3, 0.2, 0.1]
    steps: 48
    log_every: 12
  - name: reach
    drive: [1.0, -0.5, 0.4]
    duration: 2.0
    log_every: 60
output:
  joint_states: true
"""


def test_a_scene_loads_with_its_cases_and_model(scene_file):
    scene = rs.load_scene(scene_file("toy_arm_fig2.yaml"))
    assert scene.name == "toy_arm_fig2"
    assert [c["name"] for c in scene.cases][:3] == ["test1", "test2", "test3"]
    assert scene.cases[0]["mode"] == "drive"
    assert scene.model.dof == 3


def test_a_bad_scene_raises_scene_error_with_line_and_column(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("robot:\n  urdf: toy_arm\ncases:\n  - name: a\n    set: [0, 0]\n")
    with pytest.raises(rs.SceneError) as e:
        rs.load_scene(str(path))
    assert isinstance(e.value, ValueError)
    assert e.value.path == str(path) and e.value.line == 5 and e.value.column is not None
    assert str(e.value).startswith(f"{path}:5:")


def test_a_scene_error_names_the_key_at_fault_in_its_element(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("robot:\n  urdf: toy_arm\nworld:\n  timestep: -1\ncases:\n  - {name: a, set: [0, 0, 0]}\n")
    with pytest.raises(rs.SceneError) as e:
        rs.load_scene(str(path))
    assert e.value.element == "timestep" and e.value.line == 4
    assert f"{path}:4:" in str(e.value) and ": timestep: " in str(e.value)


def test_a_batch_runs_and_its_logs_read_back_into_arrays(tmp_path, cli):
    path = tmp_path / "py_scene.yaml"
    path.write_text(SCENE)
    reports = rs.run_scenes([str(path)], out=str(tmp_path / "out"), jobs=1)
    assert len(reports) == 1
    r = reports[0]
    assert r["status"] == "PASS", r
    assert r["summary"]["scene"] == "py_scene"
    log = rs.read_pose_log(r["folder"])
    assert log.cases == ["hold", "reach"]
    track = log.links["hold"]["end_effector"]
    assert track.step.tolist() == [0, 12, 24, 36, 48] or track.step[-1] == 48
    assert track.position.shape == (len(track.step), 3) and track.quaternion.shape == (len(track.step), 4)
    assert np.abs(track.position - track.fk_position).max() < 1e-6
    joint = log.joints["reach"]["joint1"]
    assert joint.position[-1] == pytest.approx(1.0, abs=1e-6)
    # the same scene through the CLI writes the same summary
    cli_out = cli("run", str(path), "--out", str(tmp_path / "cli"))
    assert cli_out.returncode == 0, cli_out.stderr
    with open(tmp_path / "cli" / "py_scene" / "summary.json") as f:
        assert json.load(f) == r["summary"]


def test_a_rerun_with_resume_skips_the_complete_scene(tmp_path):
    path = tmp_path / "py_scene.yaml"
    path.write_text(SCENE)
    out = str(tmp_path / "out")
    assert rs.run_scenes([str(path)], out=out)[0]["status"] == "PASS"
    assert rs.run_scenes([str(path)], out=out, resume=True)[0]["status"] == "SKIPPED"


def test_a_bad_scene_in_a_batch_is_reported_not_raised(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("robot: {urdf: toy_arm}\ncases: [{name: a, set: [0, 0]}]\n")
    r = rs.run_scenes([str(path)], out=str(tmp_path / "out"))[0]
    assert r["status"] == "ERROR" and "bad.yaml:" in r["error"]
    with pytest.raises(ValueError, match="jobs"):
        rs.run_scenes([str(path)], jobs=-1)


def test_read_pose_log_names_a_folder_without_logs(tmp_path):
    with pytest.raises(FileNotFoundError, match="poses.csv"):
        rs.read_pose_log(str(tmp_path))


def test_run_scenes_gives_each_scenes_summary_json_at_the_top_level(tmp_path):
    path = tmp_path / "py_scene.yaml"
    path.write_text(SCENE)
    (report,) = rs.run_scenes([str(path)], out=str(tmp_path / "out"), jobs=1)
    with open(tmp_path / "out" / "py_scene" / "summary.json") as f:
        summary = json.load(f)
    assert report["passed"] is True
    for key, value in summary.items():
        assert report[key] == value, key
    assert report["status"] == "PASS" and report["summary"] == summary  # the report's own keys stay beside them
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot: {urdf: toy_arm}\ncases: []\n")
    (failed,) = rs.run_scenes([str(bad)], out=str(tmp_path / "out"), jobs=1)
    assert failed["passed"] is False and failed["status"] == "ERROR"
