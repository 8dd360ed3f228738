# expect: 7:12: error: the value is not a real number
# expect: 8:19: error: the value is not a real number
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: sqrt(-1)*x
kinetic: x_dot**2*log(-2)
