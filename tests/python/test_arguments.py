"""Arguments the module cannot take: None, a wrong type or a wrong shape raises TypeError or ValueError in one line
naming the argument, never a crash; a sweep over the whole module checks it in a subprocess."""

import json
import os
import signal
import subprocess
import sys

import numpy as np
import pytest

import robosandbox as rs

HERE = os.path.dirname(os.path.abspath(__file__))


def one_line_error(kind, call):
    with pytest.raises(kind) as e:
        call()
    text = str(e.value)
    assert "\n" not in text, text
    return text


def test_none_as_a_world_or_renderer_model_raises_type_error_naming_it():
    assert "model: expected a robosandbox.Model, got None" in one_line_error(TypeError, lambda: rs.World(None))
    assert "model: expected a robosandbox.Model, got None" in one_line_error(TypeError, lambda: rs.Renderer(None))
    assert "model: expected a robosandbox.Model" in one_line_error(TypeError, lambda: rs.render(None))


def test_a_list_where_a_pose_goes_names_the_argument():
    arm = rs.toy_arm()
    text = one_line_error(TypeError, lambda: arm.fk([0, 0, 0], base=[1, 2, 3]))
    assert text == "base: expected a robosandbox.Pose or None, got list"
    text = one_line_error(TypeError, lambda: rs.World(arm, base=3))
    assert text == "base: expected a robosandbox.Pose or None, got int"


def test_a_call_pybind11_cannot_convert_gets_one_line_in_the_modules_words():
    assert one_line_error(TypeError, lambda: rs.load_urdf(None)) == "load_urdf(): path: expected a string, got None"
    world = rs.World(rs.toy_arm())
    assert one_line_error(TypeError, lambda: world.set_qpos(None)) == \
        "World.set_qpos(): q: expected a 1-D array of numbers, got None"
    assert one_line_error(TypeError, lambda: world.set_qpos(np.zeros((2, 3)))) == \
        "World.set_qpos(): q: expected a 1-D array of numbers, got an array of shape (2, 3)"
    assert one_line_error(TypeError, lambda: world.step(n="x")) == "World.step(): n: expected an integer, got str"
    assert one_line_error(TypeError, lambda: world.step(steps=3)) == \
        "World.step(): unexpected argument 'steps' (it takes n)"
    assert one_line_error(TypeError, lambda: rs.Camera(width=None)) == \
        "Camera(): width: expected an integer, got None"
    assert one_line_error(TypeError, lambda: rs.Pose.from_matrix(np.eye(3))) == \
        "Pose.from_matrix(): T: expected a 4x4 array of numbers, got an array of shape (3, 3)"


def test_none_as_self_through_the_class_raises_type_error():
    text = one_line_error(TypeError, lambda: rs.Pose.inv(None))
    assert text == "Pose.inv(): self: expected a robosandbox.Pose, got None"
    text = one_line_error(TypeError, lambda: rs.World.step(rs.Pose()))
    assert text == "World.step(): self: expected a robosandbox.World, got robosandbox.Pose"


def test_a_fixed_joint_with_limits_is_refused_in_words_about_fixed_joints():
    b = rs.ArticulationBuilder("r")
    root = b.create_link_builder()
    root.set_name("root")
    child = b.create_link_builder(root)
    child.set_name("child")
    text = one_line_error(ValueError, lambda: child.set_joint_properties("fixed", [[0, 1]]))
    assert text == "joint of link 'child': limits: expected [] for a fixed joint"
    text = one_line_error(ValueError, lambda: child.set_joint_properties("revolute", []))
    assert text == "joint of link 'child': limits: expected [[lower, upper]] for a revolute joint"


def test_get_joint_efforts_before_any_step_is_zero_not_a_crash():
    world = rs.World(rs.toy_arm())
    assert world.get_joint_efforts().tolist() == [0.0, 0.0, 0.0]
    world.step(1)
    assert np.isfinite(world.get_joint_efforts()).all()


def test_every_function_method_and_constructor_survives_none_and_wrong_types(tmp_path):
    proc = subprocess.run([sys.executable, os.path.join(HERE, "argument_sweep.py")], cwd=tmp_path,
                          capture_output=True, text=True, timeout=600)
    lines = proc.stdout.splitlines()
    last_call = next((line for line in reversed(lines) if line.startswith("CALL ")), "no call")
    if proc.returncode < 0:
        pytest.fail(f"the sweep died of {signal.Signals(-proc.returncode).name} at {last_call}")
    assert proc.returncode == 0 and lines[-1] == "DONE", proc.stderr[-2000:]
    results = [json.loads(line[len("RESULT "):]) for line in lines if line.startswith("RESULT ")]
    assert len(results) > 300
    bad = []
    for r in results:
        wrong_argument = "=None)" in r["what"] or "=object)" in r["what"]
        if r["raised"] is None:
            continue
        if "\n" in r["message"] or (wrong_argument and not r["value_or_type_error"]):
            bad.append(f"{r['what']}: {r['raised']}: {r['message'][:200]}")
    assert not bad, "\n".join(bad)
