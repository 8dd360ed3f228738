# expect: 9:32: error: term 'm*l*theta_dot^2/4' of kinetic energy has dimension mass*length/time^2 (force); expected energy (mass*length^2/time^2); missing a factor of length?
coordinates:
  theta: {unit: rad}
parameters:
  m: {value: 1.0, unit: kg}
  g: {value: 9.81, unit: m/s^2}
  l: {value: 1.0, unit: m}
# the first term is right, the second misses a length
kinetic: m*l^2*theta_dot^2/4 + m*l*theta_dot^2/4
potential: -m*g*l*cos(theta)
