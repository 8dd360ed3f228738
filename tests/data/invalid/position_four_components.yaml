# expect: 5:36: error: a position has at most 3 components [x, y, z], got 4
coordinates: [x]
parameters: [m]
particles:
  p: {mass: m, position: [x, 0, 0, 0]}
