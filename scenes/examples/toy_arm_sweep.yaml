# The toy arm sweeping its workspace: the motors track a cubic trajectory through both revolute joints' range
# and the prismatic joint's stroke, logged at 20 Hz, with a snapshot at every waypoint; then a linear lift.
name: toy_arm_sweep
robot:
  urdf: toy_arm
world:
  gravity: [0, 0, -9.81]
  timestep: 1/240
cases:
  - name: sweep
    trajectory:
      interpolation: cubic
      waypoints:
        - {time: 0.0, q: [0, 0, 0]}
        - {time: 1.5, q: [0.5pi, pi/3, 0.5]}
        - {time: 3.0, q: [pi, -pi/3, -0.5]}
        - {time: 4.5, q: [1.5pi, pi/4, 0.8]}
        - {time: 6.0, q: [1.9pi, -pi/4, -0.8]}
        - {time: 7.0, q: [1.9pi, 0, 0]}
    duration: 8.0         # the last second holds the final waypoint
    log_every: 12         # 240 Hz / 12 = 20 Hz
    snapshots: {times: [0, 1.5, 3.0, 4.5, 6.0], at_end: true}
    tolerance: 1e-6
  - name: lift
    trajectory:
      interpolation: linear
      waypoints:
        - {time: 0.0, q: [0.5pi, 0, 1]}
        - {time: 2.0, q: [0.5pi, 0, -1]}
    start: [0.5pi, 0, 1]
    duration: 2.5
    log_every: 24
    snapshots: {every: 120, at_end: true}
cameras:
  - {name: overview, position: [7, -7, 6], look_at: [0, 0, 1.5], up: [0, 0, 1], fov: 50, width: 640, height: 480}
  - {name: top, position: [0, 0, 12], look_at: [0, 0, 0], up: [0, 1, 0], fov: 45, width: 480, height: 480}
output:
  links: [link1, link2, link3, end_effector]
  joint_states: true
  analytic: true
  images: true
