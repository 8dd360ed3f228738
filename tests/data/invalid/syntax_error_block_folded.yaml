# expect: 8:7: error: syntax error in expression at 'x' (a missing '*'?)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: >-
  k*x**2/2
  + m x
