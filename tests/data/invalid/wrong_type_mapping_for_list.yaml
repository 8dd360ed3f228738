# expect: 5:26: error: expected a list of 1 to 3 components [x, y, z], got a mapping
coordinates: [x]
parameters: [m]
particles:
  p: {mass: m, position: {x: 1}}
