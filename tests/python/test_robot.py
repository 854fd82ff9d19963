"""Robots from Python: loading, built-in robots, the builder, the URDF writer and the loader's errors."""

import math
import os
import warnings

import numpy as np
import pytest

import robosandbox as rs

BAD_JOINT = """<robot name="bad">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="revolute">
    <parent link="a"/><child link="missing"/>
    <limit lower="-1" upper="1"/>
  </joint>
</robot>
"""

UNDEFINED_MATERIAL = """<robot name="m">
  <link name="a">
    <visual><geometry><box size="1 1 1"/></geometry><material name="nowhere"/></visual>
  </link>
</robot>
"""


def test_the_toy_arm_has_the_clis_q_order_and_limits():
    arm = rs.toy_arm()
    assert arm.dof == 3
    assert arm.joint_names == ["joint1", "joint2", "joint3"]
    assert arm.joint_types == ["revolute", "revolute", "prismatic"]
    limits = arm.joint_limits
    assert limits.shape == (3, 2)
    assert limits[0, 0] == pytest.approx(0) and limits[0, 1] == pytest.approx(2 * math.pi)
    assert limits[2].tolist() == pytest.approx([-1, 1])
    assert "end_effector" in arm.link_names and "left_pad" in arm.link_names


def test_the_toy_arms_q_order_is_the_one_the_cli_checks(cli):
    out = cli("check", "toy_arm")
    assert out.returncode == 0, out.stderr
    for name in rs.toy_arm().joint_names:
        assert name in out.stdout


def test_a_urdf_file_loads_with_its_folder_and_name(asset):
    arm = rs.load_urdf(asset("seven_dof_arm.urdf"))
    assert arm.dof == 7
    assert arm.source.endswith("seven_dof_arm.urdf")
    assert arm.total_mass > 0


def test_a_joint_with_a_missing_child_raises_robot_file_error_with_its_line(tmp_path):
    path = tmp_path / "bad.urdf"
    path.write_text(BAD_JOINT)
    with pytest.raises(rs.RobotFileError) as e:
        rs.load_urdf(str(path))
    assert isinstance(e.value, ValueError)
    assert e.value.path == str(path)
    assert str(e.value).startswith(str(path) + ":")
    assert e.value.line is not None and 2 <= e.value.line <= 7
    assert "missing" in str(e.value)


def test_a_missing_file_raises_robot_file_error_naming_it(tmp_path):
    with pytest.raises(rs.RobotFileError, match="nothing.urdf"):
        rs.load_urdf(str(tmp_path / "nothing.urdf"))


def test_an_undefined_material_warns_and_strict_makes_it_an_error(tmp_path):
    path = tmp_path / "m.urdf"
    path.write_text(UNDEFINED_MATERIAL)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        model = rs.load_urdf(str(path))
    assert any(issubclass(w.category, rs.RobotFileWarning) and "nowhere" in str(w.message) for w in caught)
    assert any("nowhere" in w for w in model.warnings)
    with pytest.raises(rs.RobotFileError, match="nowhere"):
        rs.load_urdf(str(path), strict=True)


def test_a_built_in_name_is_refused_by_load_urdf_with_a_pointer_to_builtin():
    with pytest.raises(ValueError, match="builtin"):
        rs.load_urdf("toy_arm")
    assert "toy_arm" in rs.builtin_names()
    with pytest.raises(ValueError, match="no built-in robot"):
        rs.builtin("no_such_robot")


def test_to_urdf_reads_back_to_the_same_kinematics(tmp_path):
    arm = rs.toy_arm()
    path = tmp_path / "arm.urdf"
    path.write_text(arm.to_urdf())
    again = rs.load_urdf(str(path))
    assert again.joint_names == arm.joint_names
    q = [0.3, -0.4, 0.2]
    a, b = arm.fk_matrices(q), again.fk_matrices(q)
    assert np.abs(a - b).max() < 1e-12
    assert again.to_urdf() == arm.to_urdf()


def test_check_qpos_names_the_joint_out_of_range():
    arm = rs.toy_arm()
    arm.check_qpos([0, 0, 0])
    with pytest.raises(ValueError, match="expected 3 values, got 2"):
        arm.check_qpos([0, 0])
    with pytest.raises(ValueError):
        arm.check_qpos([0, 0, 5])
    with pytest.raises(ValueError, match="finite"):
        arm.check_qpos([0, float("nan"), 0])


def test_mimic_joints_are_listed_with_leader_multiplier_and_offset(tmp_path):
    path = tmp_path / "gripper.urdf"
    path.write_text("""<robot name="g">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="f1"><inertial><mass value="0.1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="f2"><inertial><mass value="0.1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="lead" type="prismatic"><parent link="base"/><child link="f1"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="10" velocity="1"/></joint>
  <joint name="follow" type="prismatic"><parent link="base"/><child link="f2"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.04" effort="10" velocity="1"/><mimic joint="lead" multiplier="1" offset="0"/></joint>
</robot>""")
    g = rs.load_urdf(str(path))
    assert g.dof == 1
    assert g.joint_names == ["lead"]
    assert g.mimic_joints == [{"name": "follow", "leader": "lead", "multiplier": 1.0, "offset": 0.0}]
    poses = g.fk([0.03])
    assert poses["f2"].p[1] == pytest.approx(-0.03, abs=1e-12)


def _homework_arm():
    """The homework's Problem 3 arm with the builder, as a student fills in create_robot."""
    b = rs.ArticulationBuilder("toy_arm")
    base = b.create_link_builder()
    base.set_name("base")
    base.add_box_visual(rs.Pose([0, 0, 0]), half_size=[0.4, 0.4, 1.7], color=[0.6, 0.6, 0.6])
    base.add_box_collision(rs.Pose([0, 0, 0]), half_size=[0.4, 0.4, 1.7])
    turn = rs.Pose([0, 0, 0], [math.cos(math.pi / 4), 0, 0, math.sin(math.pi / 4)])  # x onto y
    link1 = b.create_link_builder(base)
    link1.set_name("link1")
    link1.add_capsule_visual(turn, radius=0.2, half_length=0.8, color=[0.9, 0.45, 0.2])
    link1.add_capsule_collision(turn, radius=0.2, half_length=0.8)
    up = rs.Pose([0, 0, 0], [math.cos(-math.pi / 4), 0, math.sin(-math.pi / 4), 0])  # x onto z
    link1.set_joint_properties("revolute", [[0, 2 * math.pi]], rs.Pose([0, 0, 1.7], up.q),
                               rs.Pose([0, -0.8, 0], up.q))
    return b


def test_the_builder_makes_a_model_whose_links_keep_their_frames():
    b = _homework_arm()
    model = b.build()
    assert model.dof == 1
    assert {"base", "link1"} <= set(model.link_names)
    poses = model.fk([0.0])
    assert poses["base"].p.tolist() == pytest.approx([0, 0, 0])
    # link1's frame sits 0.8 along +y from the joint, which is at z = 1.7 on the base
    assert poses["link1"].p.tolist() == pytest.approx([0, 0.8, 1.7], abs=1e-12)
    turned = model.fk([math.pi / 2])
    # the joint turns about the joint frame's x axis, which `up` points along world z
    assert turned["link1"].p.tolist() == pytest.approx([-0.8, 0, 1.7], abs=1e-12)
    assert model.total_mass > 0


def test_the_builder_refuses_bad_shapes_and_joints_with_value_errors():
    b = rs.ArticulationBuilder("r")
    root = b.create_link_builder()
    with pytest.raises(ValueError, match="half_size"):
        root.add_box_visual(rs.Pose(), half_size=[1, 1])
    with pytest.raises(ValueError, match="root link"):
        b.create_link_builder()
    child = b.create_link_builder(root)
    with pytest.raises(ValueError, match="joint type"):
        child.set_joint_properties("ball", [[0, 1]])
    with pytest.raises(ValueError, match="limits"):
        child.set_joint_properties("revolute", [])
    with pytest.raises(ValueError, match="color"):
        root.add_sphere_visual(rs.Pose(), 0.1, color=[2, 0, 0])


def test_an_xml_syntax_error_carries_its_line_and_column(tmp_path):
    path = tmp_path / "broken.urdf"
    path.write_text('<robot name="r">\n  <link name="a">\n  </lnk>\n</robot>\n')
    with pytest.raises(rs.RobotFileError) as e:
        rs.load_urdf(str(path))
    assert (e.value.path, e.value.line) == (str(path), 3) and e.value.column is not None and e.value.column >= 1
    assert str(e.value).startswith(f"{path}:3:{e.value.column}: XML error: ")
    path.write_text('<robot name="r">\n<link name="a">')
    with pytest.raises(rs.RobotFileError) as e:
        rs.load_urdf(str(path))
    assert e.value.line == 2 and e.value.column is not None


def test_a_model_pickles_and_deep_copies_to_the_same_kinematics(asset):
    import copy
    import pickle

    for model in (rs.toy_arm(), rs.load_urdf(asset("seven_dof_arm.urdf"))):
        back = pickle.loads(pickle.dumps(model))
        assert back.name == model.name and back.link_names == model.link_names
        assert back.joint_names == model.joint_names and back.source == model.source
        q = np.linspace(-0.3, 0.4, model.dof)
        a, b = model.fk(q), back.fk(q)
        assert all(a[n] == b[n] for n in model.link_names)
        assert copy.deepcopy(model) is model and copy.copy(model) is model  # immutable: shared


def test_poses_compare_exactly_or_within_a_tolerance_and_pickle():
    import pickle

    a = rs.Pose([1, 2, 3], [0.5, 0.5, 0.5, 0.5])
    assert a == rs.Pose([1, 2, 3], [0.5, 0.5, 0.5, 0.5]) and rs.Pose() == rs.Pose()
    assert a != rs.Pose([1, 2, 3.0000001], [0.5, 0.5, 0.5, 0.5])
    assert a.is_close(rs.Pose([1, 2, 3.0000001], [0.5, 0.5, 0.5, 0.5]), tol=1e-6)
    assert not a.is_close(rs.Pose([1, 2, 3.001], [0.5, 0.5, 0.5, 0.5]), tol=1e-6)
    assert a != "a pose" and len({a, pickle.loads(pickle.dumps(a))}) == 1
    assert np.array_equal(a.to_transformation_matrix(), a.to_matrix())
