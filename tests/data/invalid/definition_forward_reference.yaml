# expect: 7:8: error: 'z' is defined later (line 8); definitions may only use earlier ones: move it up
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
definitions:
  y: 2*z
  z: x**2
potential: k*y
