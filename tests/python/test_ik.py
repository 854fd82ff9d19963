"""Inverse kinematics from Python: one target, a batch on threads with the same answers, and clear errors."""

import numpy as np
import pytest

import robosandbox as rs


@pytest.fixture
def arm(asset):
    return rs.load_urdf(asset("seven_dof_arm.urdf"))


def _random_targets(arm, n, seed):
    rng = np.random.default_rng(seed)
    lo, hi = arm.joint_limits[:, 0], arm.joint_limits[:, 1]
    out = []
    for _ in range(n):
        X = arm.fk(rng.uniform(lo, hi))["end_effector"]
        out.append(list(X.p) + list(X.q))
    return np.array(out)


def test_ik_puts_the_link_at_the_target_pose(arm):
    X = arm.fk([0.3, -0.5, 0.2, -1.4, 0.4, 1.2, 0.1])["end_effector"]
    r = arm.ik("end_effector", X)
    assert r.converged and bool(r)
    assert r.position_error <= 1e-6 and r.rotation_error <= 1e-6
    reached = arm.fk(r.q)["end_effector"]
    assert np.linalg.norm(np.array(reached.p) - np.array(X.p)) <= 1e-6
    assert np.all(r.q >= arm.joint_limits[:, 0]) and np.all(r.q <= arm.joint_limits[:, 1])
    # the same target as seven numbers, and from a seed next to an answer: that answer, in one attempt
    again = arm.ik("end_effector", list(X.p) + list(X.q), q0=r.q + 0.01)
    assert again.converged and again.attempts == 1
    assert np.max(np.abs(again.q - r.q)) < 0.05


def test_ik_position_only_ignores_the_orientation(arm):
    r = arm.ik("end_effector", [0.3, 0.2, 0.5], position_only=True)
    assert r.converged
    assert np.linalg.norm(np.array(arm.fk(r.q)["end_effector"].p) - [0.3, 0.2, 0.5]) <= 1e-6


def test_ik_batch_gives_the_same_answers_on_any_number_of_threads(arm):
    targets = _random_targets(arm, 40, seed=4)
    one = arm.ik_batch("end_effector", targets, threads=1)
    two = arm.ik_batch("end_effector", targets, threads=2)
    assert one.q.shape == (40, 7) and one.converged.shape == (40,)
    assert np.array_equal(one.q, two.q)
    assert np.array_equal(one.converged, two.converged)
    assert one.converged.mean() >= 0.97
    single = arm.ik("end_effector", targets[7])
    assert np.array_equal(single.q, one.q[7])
    assert single.iterations == one.iterations[7]


def test_ik_refuses_bad_targets_and_models_with_one_line(arm):
    with pytest.raises(ValueError, match="pose: expected 7 values x, y, z, qw, qx, qy, qz, got 3"):
        arm.ik("end_effector", [1, 2, 3])
    with pytest.raises(ValueError, match="the quaternion is zero"):
        arm.ik("end_effector", [0, 0, 1, 0, 0, 0, 0])
    with pytest.raises(ValueError, match=r"poses: expected an \(N, 7\) array"):
        arm.ik_batch("end_effector", np.zeros((3, 4)))
    with pytest.raises(ValueError, match="q0: expected 7 values, got 2"):
        arm.ik("end_effector", [0, 0, 1, 1, 0, 0, 0], q0=[0, 0])
    with pytest.raises(ValueError, match="tolerance"):
        arm.ik("end_effector", [0, 0, 1, 1, 0, 0, 0], tolerance=0)
    miss = arm.ik("end_effector", [30, 0, 0, 1, 0, 0, 0], restarts=2)
    assert not miss.converged and miss.attempts == 3 and miss.position_error > 20
