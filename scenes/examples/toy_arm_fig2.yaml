# The built-in default job as a scene: the homework's test configurations of the toy arm (Problem 3), each
# reached from q = 0 by the joint motors under gravity, printed as Fig. 2 and checked against the analytic model.
name: toy_arm_fig2
robot:
  urdf: toy_arm
cases:
  # the three test configurations of the core check values
  - name: test1
    drive: [0, 0, 0]
    duration: 2.0
    tolerance: 1e-6
  - name: test2
    drive: [0, 0, 0.7]
    duration: 2.0
    tolerance: 1e-6
  - name: test3
    drive: [0, pi/4, 0.7]
    duration: 2.0
    tolerance: 1e-6
  # the configuration of the T(q) hint
  - name: tq_hint
    drive: [0.1pi, 0.2pi, -0.3]
    duration: 2.0
    tolerance: 1e-6
  # the third quadrant, link3 raised
  - name: third_quadrant
    drive: [1.25pi, -pi/3, -0.6]
    duration: 2.0
    tolerance: 1e-6
output:
  links: [base, link1, link2, link3, end_effector, left_pad, right_pad]
  print_poses: true
