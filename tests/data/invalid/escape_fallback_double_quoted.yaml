# expect: 6:12: error: syntax error in expression at 'x' (a missing '*'?)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: "k\tx + foo"
