# The 7-DoF arm on a table under a shelf held by two posts, all static bodies: the obstacles of
# `robosandbox collide` and `robosandbox plan` (scenes/README.md), and here a drive to its home configuration.
name: seven_dof_table
robot:
  urdf: ../../assets/seven_dof_arm.urdf
bodies:
  - {name: table, shape: box, size: [1.2, 1.2, 0.05], position: [0.45, 0, -0.03], static: true, color: [0.6, 0.45, 0.3, 1]}
  - {name: shelf, shape: box, size: [0.3, 0.8, 0.02], position: [0.75, 0, 0.5], static: true, color: [0.7, 0.7, 0.7, 1]}
  - {name: left_post, shape: box, size: [0.04, 0.04, 0.49], position: [0.75, 0.38, 0.245], static: true}
  - {name: right_post, shape: box, size: [0.04, 0.04, 0.49], position: [0.75, -0.38, 0.245], static: true}
cases:
  - name: home
    drive: [0, -0.3, 0, -2.2, 0, 2.0, 0.8]
    tolerance: 1e-6
