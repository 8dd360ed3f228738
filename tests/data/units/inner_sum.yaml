# expect: 11:19: error: term 'g' of the sum 'l - g' has dimension length/time^2 (acceleration); the other terms have length; missing a factor of time^2?
coordinates:
  l: {unit: m}
parameters:
  m: {value: 1.0, unit: kg}
  g: {value: 9.81, unit: m/s^2}
  k: {value: 40, unit: N/m}
  l0: {value: 1.0, unit: m}
kinetic: m*l_dot^2/2
# a sum inside a product is checked on its own
potential: k*(l - g)^2/2 + m*g*(l - l0)
