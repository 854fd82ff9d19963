"""The homework's Problem 3 from Python: the toy arm built link by link, its link poses (Fig. 2), T(theta), the
reachable workspace and the velocity of the left pad's centre.

    PYTHONPATH=build/python python3 examples/homework_problem3.py
"""

import math

import numpy as np

import robosandbox as rs

FIG2_LINKS = ["base", "link1", "link2", "link3", "end_effector", "left_pad", "right_pad"]


def create_robot() -> rs.Model:
    """The toy arm with the articulation builder. As in SAPIEN, capsules lie along their pose's x axis and joints
    turn about (or slide along) their joint frame's x axis."""
    c = math.cos(math.pi / 4)
    down = [c, 0, c, 0]  # a joint frame whose x axis points down (-z): both revolute joints turn about -z
    along_y = rs.Pose([0, 0, 0], [c, 0, 0, c])  # a capsule along the link's y axis
    along_z = rs.Pose([0, 0, -0.15], [c, 0, -c, 0])  # a capsule along z, 0.15 below the frame
    b = rs.ArticulationBuilder("toy_arm")

    base = b.create_link_builder()
    base.set_name("base")
    base.add_box_visual(rs.Pose([0, 0, 0.75]), half_size=[0.4, 0.4, 0.75], color=[0.45, 0.47, 0.50])
    base.add_box_collision(rs.Pose([0, 0, 0.75]), half_size=[0.4, 0.4, 0.75])

    link1 = b.create_link_builder(base)
    link1.set_name("link1")
    link1.set_joint_name("joint1")
    link1.add_capsule_visual(along_y, radius=0.2, half_length=0.8, color=[0.90, 0.45, 0.20])
    link1.add_capsule_collision(along_y, radius=0.2, half_length=0.8)
    link1.set_joint_properties("revolute", [[0, 2 * math.pi]], rs.Pose([0, 0, 1.7], down), rs.Pose([0, -0.8, 0], down))

    link2 = b.create_link_builder(link1)
    link2.set_name("link2")
    link2.set_joint_name("joint2")
    link2.add_capsule_visual(along_y, radius=0.2, half_length=0.8, color=[0.20, 0.55, 0.85])
    link2.add_capsule_collision(along_y, radius=0.2, half_length=0.8)
    link2.set_joint_properties("revolute", [[-math.pi / 2, math.pi / 2]], rs.Pose([0, 0.8, 0.4], down),
                               rs.Pose([0, -0.8, 0], down))

    link3 = b.create_link_builder(link2)
    link3.set_name("link3")
    link3.set_joint_name("joint3")
    link3.add_capsule_visual(along_z, radius=0.1, half_length=1.0, color=[0.30, 0.70, 0.35])
    link3.add_capsule_collision(along_z, radius=0.1, half_length=1.0)
    link3.set_joint_properties("prismatic", [[-1, 1]], rs.Pose([0, 1.2, 0], down), rs.Pose([0, 0, 0], down))

    ee = b.create_link_builder(link3)
    ee.set_name("end_effector")
    ee.add_box_visual(half_size=[0.1, 0.65, 0.05], color=[0.55, 0.35, 0.75])
    ee.add_box_collision(half_size=[0.1, 0.65, 0.05])
    ee.set_joint_properties("fixed", [], rs.Pose([0, 0, -1.25]))

    for name, side in (("left_pad", -0.55), ("right_pad", 0.55)):
        pad = b.create_link_builder(ee)
        pad.set_name(name)
        pad.add_box_visual(half_size=[0.1, 0.05, 0.3], color=[0.85, 0.75, 0.25])
        pad.add_box_collision(half_size=[0.1, 0.05, 0.3])
        pad.set_joint_properties("fixed", [], rs.Pose([0, side, -0.35]))
    return b.build()


def test_fk(robot: rs.Model, qpos: list[float]) -> None:
    """Prints the link poses at qpos as the homework's test_FK does."""
    print(f"Test with qpos: [{', '.join(f'{v:g}' for v in qpos)}].")
    poses = robot.fk(qpos)
    for name in FIG2_LINKS:
        print(f"Link {name}'s pose is: {poses[name]!r}.")


def main() -> None:
    robot = create_robot()
    tests: list[list[float]] = [[0, 0, 0], [0, 0, 0.7], [0, math.pi / 4, 0.7], [0.1 * math.pi, 0.2 * math.pi, -0.3],
                                [1.25 * math.pi, -math.pi / 3, -0.6]]
    for q in tests:
        test_fk(robot, q)
        # the built robot is the project's toy arm, link for link
        built, reference = robot.fk(q), rs.toy_arm().fk(q)
        assert all(np.abs(built[n].to_matrix() - reference[n].to_matrix()).max() < 1e-12 for n in FIG2_LINKS)

    print("\nT(theta) of the end effector:")
    print(robot.symbolic_fk("end_effector").text())
    T = robot.fk_matrices([0.1 * math.pi, 0.2 * math.pi, -0.3])[robot.link_names.index("end_effector")]
    print("T([0.1 pi, 0.2 pi, -0.3]) =\n" + np.array2string(T, precision=3, suppress_small=True))

    ws = robot.workspace("end_effector", samples=20000, volume_probes=4000)
    cf = ws["closed_form"]
    assert cf is not None, "the toy arm's workspace has a closed form"
    print(f"\nReachable workspace: an annular cylinder about joint 1's axis, radius {cf['radius_min']:.4f} to "
          f"{cf['radius_max']:.4f} m, height {cf['height_min']:.4f} to {cf['height_max']:.4f} m, volume "
          f"{cf['volume']:.4f} m^3 (Monte Carlo: {ws['volume']:.3f} +- {ws['volume_std']:.3f} m^3)")

    theta = np.array([-math.pi / 6, math.pi / 6, 0.5])
    theta_dot = np.array([1.0, 2.0, 1.0])
    q_e = np.array([0.0, -0.55, -0.35])  # the left pad's centre in the end effector frame
    X_se = robot.fk(theta)["end_effector"]
    q_s = X_se * q_e
    v_s = robot.point_velocity("end_effector", q_e, theta, theta_dot)
    v_e = X_se.R.T @ v_s
    print(f"\nLeft pad centre: q^e = {q_e.tolist()}, q^s = {np.round(q_s, 6).tolist()}")
    print(f"v_q^s = {np.round(v_s, 6).tolist()} m/s, v_q^e = {np.round(v_e, 6).tolist()} m/s")


if __name__ == "__main__":
    main()
