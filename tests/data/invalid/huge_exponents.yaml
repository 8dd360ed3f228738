# expect: 9:15: error: exponent is larger than 100
# expect: 10:13: error: exponent is larger than 100
# expect: 11:14: error: number's exponent is larger than 100
# expect: 12:15: error: exponent is larger than 100
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: x**99999
kinetic: 2**2**2**2**2*x_dot**2
dissipation: 1e400*x_dot**2
forces: {x: x^(10^3)}
