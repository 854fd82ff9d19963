"""The simulation from Python: state, drives, free bodies, contacts and divergence."""

import math
import threading

import numpy as np
import pytest

import robosandbox as rs


def test_set_qpos_holds_the_arm_where_fk_puts_it():
    arm = rs.toy_arm()
    world = rs.World(arm)
    q = [0.5, -0.4, 0.3]
    world.set_qpos(q)
    world.step(240)
    assert np.abs(world.get_qpos() - q).max() < 1e-6
    poses, fk = world.get_link_poses(), arm.fk(world.get_qpos())
    for name, X in fk.items():
        assert np.abs(poses[name].p - X.p).max() < 1e-9
    assert world.time == pytest.approx(1.0)


def test_a_drive_settles_on_its_target():
    world = rs.World(rs.toy_arm())
    result = world.drive_to([1.0, 0.5, -0.2], max_time=3.0, tolerance=1e-6)
    assert result["settled"], result
    assert result["max_error"] < 1e-6
    assert np.abs(world.get_qpos() - [1.0, 0.5, -0.2]).max() < 1e-6


def test_drive_targets_move_the_joints_and_release_lets_them_fall():
    world = rs.World(rs.toy_arm())
    world.set_drive_target([0.3, 0, 0])
    world.step(480)
    assert world.get_qpos()[0] == pytest.approx(0.3, abs=1e-5)
    world.release("joint3")  # the prismatic joint, vertical, falls under gravity to its limit
    world.step(240)
    assert abs(world.get_qpos()[2]) > 0.5
    with pytest.raises(ValueError, match="not a joint of q"):
        world.release("nope")
    with pytest.raises(ValueError, match="expected 0 to 2"):
        world.set_drive_velocity(3, 1.0)


def test_a_bad_q_raises_value_error_with_the_expected_size():
    world = rs.World(rs.toy_arm())
    with pytest.raises(ValueError, match="expected 3"):
        world.set_qpos([0, 0])
    with pytest.raises(ValueError):
        world.set_qpos([0, 0, 7])
    with pytest.raises(ValueError, match="timestep"):
        rs.World(rs.toy_arm(), timestep=-1)


def test_a_box_falls_onto_the_ground_and_rests_on_its_contacts():
    world = rs.World(rs.toy_arm(), ground=0.0)
    world.add_body("crate", shape="box", size=[0.4, 0.4, 0.4], mass=2.0, pose=rs.Pose([3, 3, 1.0]))
    world.step(480)
    p = world.get_body_poses()["crate"].p
    assert p[2] == pytest.approx(0.2, abs=5e-3)
    contacts = [c for c in world.get_contacts() if "body/crate" in (c["a"], c["b"])]
    assert contacts
    assert sum(c["normal_force"] for c in contacts) == pytest.approx(2.0 * 9.81, rel=0.02)
    assert world.body_definitions()[0]["name"] == "crate"


def test_a_diverging_body_raises_simulation_error_naming_it():
    world = rs.World(rs.toy_arm(), ground=0.0)
    world.add_body("rocket", pose=rs.Pose([5, 5, 5]), velocity=[1e300, 0, -1e300])
    with pytest.raises(rs.SimulationError, match="rocket"):
        world.step(10)


def test_a_floating_base_falls_under_gravity():
    world = rs.World(rs.toy_arm(), fixed_base=False, base=rs.Pose([0, 0, 10]))
    world.step(240)  # one second of free fall
    z = world.base_pose.p[2]
    assert z == pytest.approx(10 - 0.5 * 9.81, abs=0.05)
    assert world.base_twist.shape == (6,)


def test_stepping_releases_the_gil_for_other_threads():
    world = rs.World(rs.load_urdf(__import__("os").path.join(__import__("os").path.dirname(__file__), "..", "..",
                                                             "assets", "seven_dof_arm.urdf")))
    started, ticks = threading.Event(), []

    def run():
        started.set()
        world.step(6000)

    t = threading.Thread(target=run)
    t.start()
    started.wait()
    while t.is_alive():
        ticks.append(1)  # runs only while the stepping thread does not hold the GIL
        threading.Event().wait(0.001)
    t.join()
    assert len(ticks) >= 3


def test_link_poses_is_every_links_pose_as_get_link_poses_gives_it():
    arm = rs.toy_arm()
    world = rs.World(arm)
    world.set_qpos([0.3, -0.2, 0.1])
    poses = world.link_poses()
    assert list(poses) == arm.link_names
    assert all(poses[name] == pose for name, pose in world.get_link_poses().items())
    fk = arm.fk([0.3, -0.2, 0.1])
    assert all(poses[name].is_close(fk[name], 1e-6) for name in arm.link_names)


def test_a_robot_without_movable_joints_steps_as_one_rigid_body(tmp_path):
    inertial = ('<inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/>'
                '</inertial>')
    path = tmp_path / "welded.urdf"
    path.write_text(f'<robot name="welded"><link name="a">{inertial}</link><link name="b">{inertial}</link>'
                    '<joint name="weld" type="fixed"><parent link="a"/><child link="b"/>'
                    '<origin xyz="0 0 0.2"/></joint></robot>')
    model = rs.load_urdf(str(path))
    assert model.dof == 0
    world = rs.World(model)
    assert world.get_joint_efforts().shape == (0,)
    world.step(10)
    assert world.get_qpos().shape == (0,)
    floating = rs.World(model, fixed_base=False, base=rs.Pose([0, 0, 1]))
    floating.step(24)
    assert floating.base_pose.p[2] < 1.0  # it falls


def test_a_kinematics_only_arm_is_simulated_with_inertials_from_its_geometry(tmp_path):
    links = ['<link name="base"/>']
    joints = []
    for i in range(3):
        links.append(f'<link name="l{i}"><collision><origin xyz="0 0 0.15"/><geometry><box size="0.05 0.05 0.3"/>'
                     '</geometry></collision></link>')
        parent = "base" if i == 0 else f"l{i - 1}"
        joints.append(f'<joint name="j{i}" type="revolute"><parent link="{parent}"/><child link="l{i}"/>'
                      f'<origin xyz="0 0 {0 if i == 0 else 0.3}"/><axis xyz="0 1 0"/>'
                      '<limit lower="-2" upper="2" effort="100" velocity="2"/></joint>')
    path = tmp_path / "kinematic.urdf"
    path.write_text('<robot name="kinematic">' + "".join(links + joints) + "</robot>")
    model = rs.load_urdf(str(path))
    assert model.total_mass == 0
    world = rs.World(model)
    assert len(world.warnings) == 3
    assert world.warnings[0] == ("link 'l0' moves but has no <inertial>; simulated as 0.75 kg, a solid of its "
                                 "collision geometry at 1000 kg/m^3, as MuJoCo infers it")
    assert world.model is model  # the user's model is unchanged; the simulation holds the assumed inertials
    world.drive_to([0.4, -0.6, 0.3])
    assert np.max(np.abs(world.get_qpos() - [0.4, -0.6, 0.3])) < 1e-6
