# expect: 12:7: error: term 'k*x' of potential has dimension mass*length/time^2 (force); expected energy (mass*length^2/time^2); missing a factor of length?
coordinates:
  x: {unit: m}
  y: {unit: m}
parameters:
  m: {value: 1.0, unit: kg}
  k: {value: 40, unit: N/m}
kinetic: m*(x_dot^2 + y_dot^2)/2
potential: |
  k*x^2/2
    + k*y^2/2
    + k*x
