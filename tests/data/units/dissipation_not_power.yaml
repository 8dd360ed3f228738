# expect: 10:14: error: term 'c*x_dot' of dissipation has dimension mass*length/time^2 (force); expected power (mass*length^2/time^3); missing a factor of length/time (velocity)?
coordinates:
  x: {unit: m}
parameters:
  m: {value: 1.0, unit: kg}
  k: {value: 40, unit: N/m}
  c: {value: 0.5, unit: N*s/m}
kinetic: m*x_dot^2/2
potential: k*x^2/2
dissipation: c*x_dot
