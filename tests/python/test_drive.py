"""Drive properties and torque control of a World: a joint's spring-damper drive against its closed form."""
import math

import numpy as np
import pytest

import robosandbox as rs

URDF = """<robot name='one'><link name='base'/>
<link name='arm'><inertial><mass value='1'/><inertia ixx='0.1' iyy='0.1' izz='0.1' ixy='0' ixz='0' iyz='0'/></inertial></link>
<joint name='j' type='continuous'><parent link='base'/><child link='arm'/><axis xyz='0 0 1'/>
<limit effort='100' velocity='100'/></joint></robot>"""


@pytest.fixture
def one_joint(tmp_path):
    path = tmp_path / "one.urdf"
    path.write_text(URDF)
    return rs.load_urdf(str(path))


def test_a_drive_property_gives_the_closed_form_step_response(one_joint):
    world = rs.World(one_joint, timestep=2.5e-4)
    world.set_drive_property("j", stiffness=10.0, damping=1.0)
    assert world.get_drive_property("j") == {"stiffness": 10.0, "damping": 1.0, "force_limit": math.inf,
                                             "gravity_compensation": False}
    world.set_drive_target([1.0])
    world.step(4000)  # 1 s
    w0, zeta = 10.0, 0.5
    wd = w0 * math.sqrt(1 - zeta * zeta)
    expected = 1 - math.exp(-zeta * w0) * (math.cos(wd) + zeta / math.sqrt(1 - zeta * zeta) * math.sin(wd))
    assert world.get_qpos()[0] == pytest.approx(expected, abs=2e-3)


def test_set_qf_is_torque_control_and_bad_drives_are_value_errors(one_joint):
    world = rs.World(one_joint, timestep=1e-3)
    world.release("j")
    world.set_qf(np.array([0.3]))
    world.step(500)
    assert world.get_qvel()[0] == pytest.approx(1.5, rel=1e-9)
    assert list(world.get_qf()) == [0.3]
    with pytest.raises(ValueError, match="joint 'j': drive stiffness must be >= 0, got -1"):
        world.set_drive_property("j", stiffness=-1.0, damping=0.0)
    with pytest.raises(ValueError, match="expected 1 joint forces, got 2"):
        world.set_qf([0.0, 0.0])


def test_a_free_body_is_placed_pushed_and_read_back_in_the_world_frame():
    world = rs.World(rs.toy_arm(), gravity=[0, 0, 0])
    world.add_body("crate", shape="box", size=[0.1, 0.1, 0.1], mass=2.0, pose=rs.Pose([3, 0, 1]),
                   rolling_friction=0.01, spinning_friction=0.02)
    world.set_body_pose("crate", rs.Pose([4, 0, 1]))
    assert np.allclose(world.get_body_poses()["crate"].p, [4, 0, 1])
    world.set_body_velocity("crate", [1, 0, 0])
    v, w = world.get_body_velocity(0)
    assert list(v) == [1, 0, 0] and list(w) == [0, 0, 0]
    world.apply_body_force("crate", [0, 2 * 240.0, 0])  # one step of 480 N on 2 kg: +1 m/s along y
    world.step()
    v, _ = world.get_body_velocity("crate")
    assert v[1] == pytest.approx(1.0, rel=1e-9)
    world.step()
    assert world.get_body_velocity("crate")[0][1] == pytest.approx(1.0, rel=1e-9)  # the force was for one step
    with pytest.raises(ValueError, match="body 'box': no free body of that name"):
        world.set_body_pose("box", rs.Pose())


def test_a_link_material_is_set_read_back_and_checked(one_joint):
    world = rs.World(one_joint)
    assert world.get_link_material("arm") == {"friction": 0.5, "rolling_friction": 0.0, "spinning_friction": 0.0,
                                              "restitution": 0.0}
    world.set_link_material("arm", friction=1.2, spinning_friction=0.003, restitution=0.5)
    m = world.get_link_material(1)
    assert m["friction"] == pytest.approx(1.2) and m["spinning_friction"] == pytest.approx(0.003)
    assert m["restitution"] == pytest.approx(0.5) and m["rolling_friction"] == 0.0
    with pytest.raises(ValueError, match="link 'arm': restitution must be in"):
        world.set_link_material("arm", restitution=1.5)
