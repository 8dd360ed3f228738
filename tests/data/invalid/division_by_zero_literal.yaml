# expect: 6:14: error: division by zero
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: k/0 + 1/(2 - 2)
