# expect: 6:16: error: number is too large (beyond floating point range)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: exp(exp(exp(100)))*x
