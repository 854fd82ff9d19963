# a timestep Bullet rounds to no step at all (once a crash in the step)
robot: {urdf: toy_arm}
world: {timestep: 1e-16}
cases:
  - {name: c, set: [0, 0, 0]}
