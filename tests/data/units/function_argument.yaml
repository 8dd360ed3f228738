# expect: 12:23: error: argument 'l' of cos has dimension length; expected dimensionless (an angle in rad or deg, or a ratio); one factor of length too many?
# expect: 14:9: error: exponent 'l' has dimension length; an exponent must be dimensionless
# expect: 15:8: error: exponent 'theta' of a quantity with dimension length must be a number
# expect: 16:28: error: the arguments of atan2 differ in dimension: 'l' has length, 'm' has mass
coordinates:
  theta: {unit: rad}
parameters:
  m: {value: 1.0, unit: kg}
  g: {value: 9.81, unit: m/s^2}
  l: {value: 1.0, unit: m}
kinetic: m*l^2*theta_dot^2/2
potential: -m*g*l*cos(l)
definitions:
  a: 2**l
  b: l^theta
  c: sin(theta) + atan2(l, m)
