# The 7-DoF arm following a trajectory through four waypoints (cubic), then holding the last one.
name: seven_dof_trajectory
robot:
  urdf: ../../assets/seven_dof_arm.urdf
world:
  gravity: [0, 0, -9.81]
cases:
  - name: wave
    trajectory:
      interpolation: cubic
      waypoints:
        - {time: 0.0, q: [0, 0, 0, -pi/2, 0, pi/2, 0]}
        - {time: 1.0, q: [0.6, 0.4, -0.3, -1.2, 0.5, 1.9, 0.3]}
        - {time: 2.0, q: [-0.5, -0.3, 0.4, -2.0, -0.4, 1.2, -0.6]}
        - {time: 3.0, q: [0.2, 0.2, 0, -1.8, 0, 2.0, 0.7]}
    duration: 4.0
    log_every: 24
    tolerance: 1e-6
output:
  joint_states: true
