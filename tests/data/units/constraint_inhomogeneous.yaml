# expect: 12:17: error: term 'l' of constraint has dimension length; the other terms have area (length^2); missing a factor of length?
coordinates:
  x: {unit: m}
  y: {unit: m}
parameters:
  m: {value: 1.0, unit: kg}
  g: {value: 9.81, unit: m/s^2}
  l: {value: 1.0, unit: m}
kinetic: m*(x_dot^2 + y_dot^2)/2
potential: m*g*y
constraints:
  - x^2 + y^2 - l
