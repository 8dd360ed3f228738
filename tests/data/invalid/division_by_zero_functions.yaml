# expect: 9:14: error: log(0) is not finite
# expect: 10:10: error: tan() is not finite at this argument
# expect: 11:14: error: atan2(0, 0) is undefined
# expect: 12:13: error: division by zero (zero to a negative power)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: x*log(0)
kinetic: tan(pi/2)*x_dot**2
dissipation: atan2(0, 0)
forces: {x: 0**-1}
