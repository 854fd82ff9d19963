# The playground of the homework's Problem 1: boxes, spheres, capsules and a cylinder dropped onto the ground
# beside the toy arm, which stays still (set at q = 0, then driven to a pose turned away from the bodies).
name: playground
robot:
  urdf: toy_arm
  base: {position: [0, 0, 0], rpy: [0, 0, 0]}
world:
  gravity: [0, 0, -9.81]
  timestep: 1/240
  solver_iterations: 50
  ground: {height: 0, friction: 0.8}
bodies:
  # a stack of three crates, each dropped 0.2 m above the one below
  - {name: crate1, shape: box, size: [0.4, 0.4, 0.4], mass: 2.0, position: [2.5, -2.0, 0.3], color: [0.8, 0.5, 0.2, 1]}
  - {name: crate2, shape: box, size: [0.4, 0.4, 0.4], mass: 2.0, position: [2.5, -2.0, 0.9], color: [0.7, 0.45, 0.2, 1]}
  - {name: crate3, shape: box, size: [0.4, 0.4, 0.4], mass: 2.0, position: [2.52, -2.02, 1.5], rpy: [0, 0, pi/12],
     color: [0.6, 0.4, 0.2, 1]}
  - name: ball1
    shape: sphere
    radius: 0.15
    mass: 0.5
    position: [3.5, -1.5, 1.0]
    restitution: 0.5
    color: [0.2, 0.4, 0.9, 1]
  - name: ball2
    shape: sphere
    radius: 0.2
    mass: 1.0
    position: [3.5, -2.6, 2.0]
    velocity: [-0.5, 0, 0]
    friction: 0.4
    color: [0.9, 0.2, 0.3]
  - {name: pill1, shape: capsule, radius: 0.1, length: 0.4, mass: 0.6, position: [1.8, -3.0, 1.2], rpy: [pi/2, 0, 0]}
  - {name: pill2, shape: capsule, radius: 0.1, length: 0.4, mass: 0.6, position: [1.8, -3.0, 1.8],
     quaternion: [0.7071067811865476, 0, 0.7071067811865476, 0], angular_velocity: [0, 0, 2]}
  - {name: can, shape: cylinder, radius: 0.15, length: 0.3, mass: 0.8, position: [4.0, -3.0, 0.5], friction: 0.6}
cases:
  - name: still
    set: [0, 0, 0]
    duration: 3.0
    log_every: 24
    snapshots: {times: [0.5, 1.0, 2.0], at_end: true}
  - name: turned_away
    drive: [pi/4, 0, 0]
    duration: 3.0
    log_every: 24
    snapshots: {at_end: true}
cameras:
  - {name: bodies, position: [7, -7, 4], look_at: [2.5, -2.2, 0.5], up: [0, 0, 1], fov: 45, width: 640, height: 480}
output:
  joint_states: true
  images: true
