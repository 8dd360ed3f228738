# expect: 8:14: error: division by zero
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
definitions:
  d: x - x
potential: k/(x - x) + m/d
