"""Poses, rotations, kinematics and dynamics from Python, against the CLI and the homework's values."""

import json
import math

import numpy as np
import pytest

import robosandbox as rs
from robosandbox import so3

def test_poses_print_as_the_cli_prints_them(cli):
    q = [0, math.pi / 4, 0.7]
    out = cli("fk", "--robot", "toy_arm", "--qpos", "0,pi/4,0.7")
    assert out.returncode == 0, out.stderr
    poses = rs.toy_arm().fk(q)
    printed = [line for line in out.stdout.splitlines() if "Pose(" in line]
    assert printed
    for line in printed:
        name = line.split("Link ", 1)[1].split("'s pose", 1)[0]
        assert repr(poses[name]) in line
    assert repr(rs.Pose([1, 2, 3], [1, 0, 0, 0])) == "Pose([1, 2, 3], [1, 0, 0, 0])"


def test_fk_equals_the_clis_fk_json(cli):
    q = [0.7, -0.3, 0.4]
    out = cli("fk", "--robot", "toy_arm", "--qpos", ",".join(map(str, q)), "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    poses = rs.toy_arm().fk(q)
    assert data["joints"] == rs.toy_arm().joint_names
    for link in data["links"]:
        X = poses[link["name"]]
        assert np.abs(X.p - np.array(link["position"])).max() < 1e-12
        qa, qb = X.q, np.array(link["quaternion"])
        assert min(np.abs(qa - qb).max(), np.abs(qa + qb).max()) < 1e-12


def test_pose_composition_inverse_and_matrix_agree():
    a = rs.Pose([1, 2, 3], so3.quat_from_exp([0.1, -0.2, 0.3]))
    b = rs.Pose([-0.5, 0.1, 2], so3.quat_from_exp([0.4, 0.2, -0.1]))
    assert np.abs((a * b).to_matrix() - a.to_matrix() @ b.to_matrix()).max() < 1e-12
    assert np.abs((a * a.inv()).to_matrix() - np.eye(4)).max() < 1e-12
    assert np.abs(rs.Pose.from_matrix(a.to_matrix()).to_matrix() - a.to_matrix()).max() < 1e-12
    p = np.array([0.3, 0.2, 0.1])
    assert np.abs(a * p - (a.to_matrix() @ np.append(p, 1))[:3]).max() < 1e-12
    with pytest.raises(ValueError, match="expected 3 values, got 2"):
        rs.Pose([1, 2], [1, 0, 0, 0])
    with pytest.raises(ValueError, match="non-zero"):
        rs.Pose([0, 0, 0], [0, 0, 0, 0])


def test_so3_round_trips_and_the_exp_of_a_sum_is_not_the_product():
    w1, w2 = np.array([0.3, 0.1, -0.2]), np.array([-0.1, 0.5, 0.2])
    R = so3.exp(w1)
    assert np.abs(so3.log(R) - w1).max() < 1e-12
    assert np.abs(so3.quat_to_matrix(so3.matrix_to_quat(R)) - R).max() < 1e-12
    assert np.abs(so3.skew(w1) @ w2 - np.cross(w1, w2)).max() < 1e-15
    assert np.abs(so3.exp(w1 + w2) - so3.exp(w1) @ so3.exp(w2)).max() > 1e-3
    q = so3.matrix_to_quat(R)
    axis, angle = so3.axis_angle(q)
    assert angle == pytest.approx(np.linalg.norm(w1))
    # double cover: -q is the same rotation, its exponential coordinates 2 pi apart along the axis
    e1, e2 = so3.exp_from_quat(q), so3.exp_from_quat(-q)
    assert np.linalg.norm(e2 - e1) == pytest.approx(2 * math.pi)
    assert so3.geodesic_angle(q, -q) == pytest.approx(0, abs=1e-12)
    mid = so3.midpoint([1, 0, 0, 0], so3.quat_from_exp([0, 0, 1]))
    assert np.abs(mid - so3.quat_from_exp([0, 0, 0.5])).max() < 1e-12
    with pytest.raises(ValueError, match="rotation matrix"):
        so3.log(np.ones((3, 3)))


def test_t_of_theta_matches_the_homework_hint():
    arm = rs.toy_arm()
    T = arm.fk_matrices([0.1 * math.pi, 0.2 * math.pi, -0.3])[arm.link_names.index("end_effector")]
    hint = np.array([[0.588, 0.809, 0, 2.112], [-0.809, 0.588, 0, 2.697], [0, 0, 1, 1.15], [0, 0, 0, 1]])
    assert np.abs(T - hint).max() < 1e-3
    sym = arm.symbolic_fk("end_effector")
    assert "q1 + q2" in sym.text()
    assert "bmatrix" in sym.latex()
    X = sym.evaluate([0.1 * math.pi, 0.2 * math.pi, -0.3])
    assert np.abs(X.to_matrix() - T).max() < 1e-12


def test_fk_batch_equals_fk_row_by_row():
    arm = rs.toy_arm()
    rng = np.random.default_rng(1)
    Q = rng.uniform([0, -1.5, -1], [6.2, 1.5, 1], size=(50, 3))
    batch = arm.fk_batch(Q)
    assert batch.shape == (50, len(arm.link_names), 4, 4)
    for k in (0, 17, 49):
        assert np.abs(batch[k] - arm.fk_matrices(Q[k])).max() < 1e-15
    with pytest.raises(ValueError, match=r"expected \(N, 3\)"):
        arm.fk_batch(np.zeros((4, 2)))


def test_the_space_jacobian_is_the_derivative_of_fk():
    arm = rs.load_urdf(__import__("os").path.join(__import__("os").path.dirname(__file__), "..", "..", "assets",
                                                  "seven_dof_arm.urdf"))
    rng = np.random.default_rng(2)
    lim = arm.joint_limits
    q = rng.uniform(np.maximum(lim[:, 0], -2), np.minimum(lim[:, 1], 2))
    link = arm.link_names[-1]
    J = arm.jacobian(link, q, "space")
    Jb = arm.jacobian(link, q, "body")
    assert J.shape == (6, arm.dof)
    h = 1e-6
    T0 = arm.fk_matrices(q)[-1]
    for i in range(arm.dof):
        dq = np.zeros(arm.dof)
        dq[i] = h
        dT = (arm.fk_matrices(q + dq)[-1] - arm.fk_matrices(q - dq)[-1]) / (2 * h)
        # space twist: [v; w] with [w] = dR R^T and v = dp - w x p
        W = dT[:3, :3] @ T0[:3, :3].T
        w = np.array([W[2, 1], W[0, 2], W[1, 0]])
        v = dT[:3, 3] - np.cross(w, T0[:3, 3])
        assert np.abs(J[:, i] - np.concatenate([v, w])).max() < 1e-6
    Ad = np.zeros((6, 6))
    R, p = T0[:3, :3], T0[:3, 3]
    Ad[:3, :3], Ad[3:, 3:], Ad[:3, 3:] = R, R, so3.skew(p) @ R
    assert np.abs(Ad @ Jb - J).max() < 1e-10
    with pytest.raises(ValueError, match="frame"):
        arm.jacobian(link, q, "world")
    with pytest.raises(ValueError, match="no such link"):
        arm.jacobian("nope", q)


def test_the_left_pads_velocity_is_the_derivative_of_its_position():
    arm = rs.toy_arm()
    q, qd = np.array([-math.pi / 6, math.pi / 6, 0.5]), np.array([1.0, 2.0, 1.0])
    v = arm.point_velocity("left_pad", [0, 0, 0], q, qd)
    h = 1e-6
    p = lambda t: arm.fk(q + t * qd)["left_pad"].p  # noqa: E731
    assert np.abs(v - (p(h) - p(-h)) / (2 * h)).max() < 1e-8
    assert np.abs(arm.point_jacobian("left_pad", [0, 0, 0], q) @ qd - v).max() < 1e-12


def test_dynamics_round_trips_and_the_mass_matrix_is_positive_definite(asset):
    arm = rs.load_urdf(asset("seven_dof_arm.urdf"))
    rng = np.random.default_rng(3)
    q, qd, qdd = (rng.uniform(-1, 1, arm.dof) for _ in range(3))
    tau = arm.inverse_dynamics(q, qd, qdd)
    assert np.abs(arm.forward_dynamics(q, qd, tau) - qdd).max() < 1e-9
    M = arm.mass_matrix(q)
    assert np.abs(M - M.T).max() < 1e-12
    assert np.linalg.eigvalsh(M).min() > 0
    assert np.abs(M @ qdd + arm.coriolis_torques(q, qd) + arm.gravity_torques(q) - tau).max() < 1e-9
    assert arm.kinetic_energy(q, qd) == pytest.approx(0.5 * qd @ M @ qd, rel=1e-10)
    Mf = arm.floating_mass_matrix(q)
    assert Mf.shape == (6 + arm.dof, 6 + arm.dof)
    assert np.abs(Mf[6:, 6:] - M).max() < 1e-10
    with pytest.raises(ValueError, match="qd: expected 7 values, got 3"):
        arm.inverse_dynamics(q, qd[:3], qdd)


def test_the_workspace_of_the_toy_arm_has_its_closed_form():
    ws = rs.toy_arm().workspace("end_effector", samples=2000, volume_probes=500)
    assert ws["points"].shape == (2000, 3)
    closed = ws["closed_form"]
    assert closed is not None
    assert closed["radius_max"] == pytest.approx(3.6)
    assert closed["radius_min"] == pytest.approx(math.sqrt(1.6 ** 2 + 2.0 ** 2), rel=1e-9)
    assert ws["radius_max"] <= closed["radius_max"] + 1e-9


def test_a_floating_joint_has_seven_values_of_q_and_six_jacobian_columns(tmp_path):
    path = tmp_path / "held.urdf"
    path.write_text(
        '<robot name="held"><link name="hand"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>'
        '</link><link name="ball"/><link name="pin"/>'
        '<joint name="loose" type="floating"><parent link="hand"/><child link="ball"/><origin xyz="0 0 1"/></joint>'
        '<joint name="spin" type="continuous"><parent link="ball"/><child link="pin"/><origin xyz="0.1 0 0"/>'
        '<axis xyz="0 0 1"/></joint></robot>')
    model = rs.load_urdf(str(path))
    assert model.dof == 8 and model.nv == 7
    assert model.joint_names == ["loose/x", "loose/y", "loose/z", "loose/qw", "loose/qx", "loose/qy", "loose/qz",
                                 "spin"]
    assert list(model.neutral_qpos) == [0, 0, 0, 1, 0, 0, 0, 0]
    assert np.abs(model.fk(model.neutral_qpos)["ball"].p - np.array([0, 0, 1])).max() == 0
    s = 1 / math.sqrt(2)
    q = np.array([0.2, 0.0, 0.0, s, 0.0, 0.0, s, 0.0])  # a quarter turn about z
    pin = model.fk(q)["pin"]
    assert np.abs(pin.p - np.array([0.2, 0.1, 1.0])).max() < 1e-15
    J = model.jacobian("pin", q, "body")
    assert J.shape == (6, 7)
    # turning the ball about its own z moves the pin, 0.1 m out along the ball's x, along the pin's y
    assert np.abs(J[:, 5] - np.array([0, 0.1, 0, 0, 0, 1])).max() < 1e-15
    with pytest.raises(ValueError, match=r"quaternion \(qw, qx, qy, qz\) has norm 0.5, expected 1"):
        model.fk(np.array([0, 0, 0, 0.5, 0, 0, 0, 0.0]))
    with pytest.raises(ValueError, match="floating inside the tree"):
        rs.World(model)
    with pytest.raises(ValueError, match="the dynamics does not support joint 'loose'"):
        model.inverse_dynamics(q, np.zeros(7), np.zeros(7))
