# expect: 6:12: error: expected an expression for the potential energy, got a list
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: [k, x]
