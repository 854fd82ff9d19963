# numbers at the edge of the doubles, where sums overflow
robot: {urdf: toy_arm, base: {position: [1e308, 1e308, 0], quaternion: [1e308, 1e308, 0, 0]}}
world: {gravity: [1e308, 0, -1e308], timestep: 1e-6}
bodies:
  - {name: b, shape: box, size: [1e308, 1e308, 1e308], mass: 1e308, position: [1e308, 0, 0], velocity: [1e308, 0, 0]}
cases:
  - {name: c, drive: [1e308, -1e308, 1e308], duration: 1e308, log_every: 1}
