# The toy car of SAPIEN's articulation tutorial driving on the ground: a floating base on four wheels whose
# joints are driven by velocity motors, and a steering joint held by its position motor. Wheel radius 0.15 m,
# wheelbase 1.6 m, track 1.2 m; 10 rad/s on the wheels is 1.5 m/s.
name: toy_car_drive
robot:
  urdf: ../../assets/toy_car.urdf
  base: {position: [0, 0, 0.41], rpy: [0, 0, 0]}   # wheels 1 cm above the ground
  fixed_base: false
  friction: 1.0
world:
  gravity: [0, 0, -9.81]
  timestep: 1/240
  solver_iterations: 50
  ground: {height: 0, friction: 1.0}
cases:
  # all four wheels at 10 rad/s, steering straight: 1.5 m/s along x
  - name: straight
    velocity:
      qvel: {front_left_wheel_joint: 10, front_right_wheel_joint: 10, rear_left_wheel_joint: 10,
             rear_right_wheel_joint: 10}
      q: {front_steering_joint: 0}
    duration: 3.0
    log_every: 24
    snapshots: {times: [1.5], at_end: true}
  # rear-wheel drive on a left turn: steering 0.3 rad about the leaning kingpin (0.296 rad of wheel heading),
  # circle radius R = 1.6 / tan(0.296) = 5.26 m about the rear axle's centre; the rear wheels turn at the
  # speeds of a differential, 1.5 m/s * (R -/+ 0.6) / R / 0.15 m; the front wheels roll freely
  - name: circle_left
    velocity:
      qvel: {rear_left_wheel_joint: 8.859, rear_right_wheel_joint: 11.141}
      q: {front_steering_joint: 0.3}
      free: [front_left_wheel_joint, front_right_wheel_joint]
    duration: 6.0
    log_every: 24
    snapshots: {every: 480, at_end: true}
  # backing up with the steering turned right
  - name: reverse_right
    velocity:
      qvel: {rear_left_wheel_joint: -6, rear_right_wheel_joint: -6}
      q: {front_steering_joint: -0.4}
      free: [front_left_wheel_joint, front_right_wheel_joint]
    duration: 3.0
    log_every: 24
    snapshots: {at_end: true}
cameras:
  - {name: overview, position: [-3, -4.5, 4], look_at: [1.2, 2.2, 0], up: [0, 0, 1], fov: 55, width: 640, height: 480}
output:
  joint_states: true
  images: true
