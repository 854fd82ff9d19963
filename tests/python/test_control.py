"""Arm controllers from Python: a Controller's action space, joint steps from where the joints are, and refusals."""
import os

import numpy as np
import pytest

import robosandbox as rs

ROBOTS = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "robots")
PANDA = os.path.join(ROBOTS, "example-robot-data", "robots", "panda_description", "urdf", "panda.urdf")


@pytest.fixture
def panda_world():
    if not os.path.exists(PANDA):
        pytest.skip("no panda under ../shared/robots")
    model = rs.load_urdf(PANDA, package_paths=[ROBOTS])
    world = rs.World(model, solver_iterations=50)
    q = np.array([0.0, 0.0, 0.0, -1.57, 0.0, 1.57, 0.78, 0.04])
    world.set_qpos(q)
    return world, q


def test_the_control_modes_are_maniskills():
    assert rs.control_modes() == ["pd_joint_pos", "pd_joint_delta_pos", "pd_ee_delta_pose"]


def test_a_delta_controller_steps_a_joint_and_holds_the_rest(panda_world):
    world, q0 = panda_world
    c = rs.Controller(world, "pd_joint_delta_pos", tool_link="panda_hand_tcp", finger_joint="panda_finger_joint1")
    assert c.action_size == 8 and c.steps_per_action == 12
    assert list(c.action_low) == [-1.0] * 8 and list(c.action_high) == [1.0] * 8
    action = np.zeros(8)
    action[0], action[7] = 1.0, 1.0
    for _ in range(10):
        c.step(action)
    q = world.get_qpos()
    assert 0.1 < q[0] - q0[0] < 1.0
    # the others are aimed at where they are each action: joint 1's swing pushes them a few mrad, never back
    assert np.max(np.abs(q[1:7] - q0[1:7])) < 1e-2
    assert world.time == pytest.approx(10 * 12 / 240.0)


def test_an_end_effector_controller_needs_its_link_and_a_rate_that_divides_the_worlds(panda_world):
    world, _ = panda_world
    c = rs.Controller(world, "pd_ee_delta_pose", tool_link="panda_hand_tcp", finger_joint="panda_finger_joint1")
    assert c.action_size == 7
    with pytest.raises(ValueError, match="tool_link"):
        rs.Controller(world, "pd_ee_delta_pose")
    with pytest.raises(ValueError, match="control_rate: 7"):
        rs.Controller(world, control_rate=7.0)
    with pytest.raises(ValueError, match="control mode 'pd_ee_pose'"):
        rs.Controller(world, "pd_ee_pose")
    with pytest.raises(ValueError, match="action: expected 7 values, got 2"):
        c.step(np.zeros(2))
