# expect: 8:9: error: '(' is never closed
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: |
  k*x**2/2
    + m*(x
