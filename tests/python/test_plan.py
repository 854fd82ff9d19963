"""Motion planning from Python: around a post, the same path for the same seed, a goal pose, clear errors."""

import numpy as np
import pytest

import robosandbox as rs

ARM = """<robot name="planar"><link name="base"/>
  <link name="l1"><collision><origin xyz="0.5 0 0"/><geometry><box size="0.9 0.1 0.1"/></geometry></collision></link>
  <link name="l2"><collision><origin xyz="0.5 0 0"/><geometry><box size="0.9 0.1 0.1"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="2"/></joint>
</robot>
"""


@pytest.fixture
def arm(tmp_path):
    path = tmp_path / "planar.urdf"
    path.write_text(ARM)
    return rs.load_urdf(str(path))


@pytest.fixture
def checker(arm):
    post = {"name": "post", "shape": "box", "size": [0.3, 0.3, 1], "pose": rs.Pose([1.3, 1.0, 0])}
    return rs.CollisionChecker(arm, bodies=[post], sample_pairs=0)


def test_plan_goes_around_the_post_and_repeats_with_its_seed(arm, checker):
    start, goal = [-0.2, 0.3], [1.9, -0.3]
    p = rs.plan(arm, start, goal=goal, checker=checker, seed=3)
    assert p["solved"], p["message"]
    assert p["waypoints"].shape[1] == 2 and len(p["waypoints"]) >= 3
    assert np.allclose(p["trajectory"][0], start) and np.allclose(p["trajectory"][-1], goal)
    assert p["times"].shape == (len(p["trajectory"]),)
    assert np.all(np.diff(p["times"]) > 0)
    assert not any(checker.in_collision(q) for q in p["trajectory"])
    again = rs.plan(arm, start, goal=goal, checker=checker, seed=3)
    assert np.array_equal(p["trajectory"], again["trajectory"])


def test_plan_to_a_pose_and_failures(arm, checker):
    X = arm.fk([1.9, -0.3])["l2"]
    p = rs.plan(arm, [-0.2, 0.3], goal_pose=X, link="l2", checker=checker)
    assert p["solved"], p["message"]
    assert np.linalg.norm(np.array(arm.fk(p["goal"])["l2"].p) - np.array(X.p)) < 1e-6
    blocked = rs.plan(arm, [0, 0], goal=[0, 1.2], checker=checker)
    assert not blocked["solved"] and "the goal collides" in blocked["message"]
    with pytest.raises(ValueError, match="unknown planner 'Teleport'"):
        rs.plan(arm, [0, 0], goal=[0.1, 0], planner="Teleport")
    with pytest.raises(ValueError, match="give goal"):
        rs.plan(arm, [0, 0])


def test_plan_takes_bodies_as_dicts_and_ik_answers_qpos(arm):
    post = {"name": "post", "shape": "box", "size": [0.3, 0.3, 1], "pose": rs.Pose([1.3, 1.0, 0])}
    p = rs.plan(arm, [-0.2, 0.3], goal=[1.9, -0.3], bodies=[post])
    assert p["solved"] and len(p["waypoints"]) >= 3  # around the post, not straight through it
    with pytest.raises(ValueError, match="give a checker, or bodies"):
        rs.plan(arm, [0, 0], goal=[0.1, 0], bodies=[post], checker=rs.CollisionChecker(arm, sample_pairs=0))
    r = arm.ik("l2", arm.fk([0.4, 0.5])["l2"], position_only=True)
    assert r.converged and np.array_equal(r.qpos, r.q)
