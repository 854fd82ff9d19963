"""Collision checks from Python: a folded arm and a wall, the pairs left out, static bodies in a World."""

import numpy as np
import pytest

import robosandbox as rs

FOLDER = """<robot name="folder">
  <link name="l1"><collision><origin xyz="0.5 0 0"/><geometry><box size="0.9 0.2 0.2"/></geometry></collision></link>
  <link name="l2"><collision><origin xyz="0.5 0 0"/><geometry><box size="0.9 0.2 0.2"/></geometry></collision></link>
  <link name="l3"><collision><origin xyz="0.5 0 0"/><geometry><box size="0.9 0.2 0.2"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
</robot>
"""


@pytest.fixture
def folder(tmp_path):
    path = tmp_path / "folder.urdf"
    path.write_text(FOLDER)
    return rs.load_urdf(str(path))


def test_a_folded_arm_collides_with_itself_and_a_wall(folder):
    wall = {"name": "wall", "shape": "box", "size": [2, 0.2, 2], "pose": rs.Pose([2.5, 1, 0])}
    checker = rs.CollisionChecker(folder, bodies=[wall], sample_pairs=0)
    assert not checker.in_collision([0, 0])
    pairs = checker.check([3.1, 3.1])
    assert [(p["a"], p["b"]) for p in pairs] == [("l1", "l3")]
    assert pairs[0]["distance"] < 0
    touching = checker.check([0, 1.5])
    assert [(p["a"], p["b"]) for p in touching] == [("l3", "body/wall")]
    assert touching[0]["normal"].shape == (3,)
    assert checker.disabled_pairs == [("l1", "l2", "Adjacent"), ("l2", "l3", "Adjacent")]
    assert not rs.CollisionChecker(folder, self_collision=False, sample_pairs=0).in_collision([3.1, 3.1])


def test_bad_bodies_and_q_are_refused_with_one_line(folder):
    with pytest.raises(ValueError, match=r"bodies\[0\]: unknown key 'colour'"):
        rs.CollisionChecker(folder, bodies=[{"colour": "red"}])
    with pytest.raises(ValueError, match="collision margin must be in"):
        rs.CollisionChecker(folder, margin=1.0)
    checker = rs.CollisionChecker(folder, sample_pairs=0)
    with pytest.raises(ValueError, match="q: expected 2 values, got 3"):
        checker.check([0, 0, 0])


def test_a_static_body_in_a_world_holds_a_cube(asset):
    world = rs.World(rs.toy_arm(), ground=None)
    world.add_body("table", size=[1, 1, 0.1], pose=rs.Pose([5, 0, 0]), static=True)
    world.add_body("cube", size=[0.1, 0.1, 0.1], pose=rs.Pose([5, 0, 0.11]))
    world.step(480)
    poses = world.get_body_poses()
    assert np.allclose(poses["table"].p, [5, 0, 0])
    assert abs(poses["cube"].p[2] - 0.1) < 2e-3
