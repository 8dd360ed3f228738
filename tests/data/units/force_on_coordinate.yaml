# expect: 13:6: error: term 'F*l' of force on 'l' has dimension mass*length^2/time^2 (energy); expected force (mass*length/time^2); one factor of length too many?
# expect: 14:16: error: term 'tau' of force on 'theta' has dimension mass*length^2/time^3 (power); expected energy (mass*length^2/time^2); missing a factor of time?
coordinates:
  l: {unit: m}
  theta: {unit: deg}
parameters:
  m: {value: 1.0, unit: kg}
  F: {value: 1.0, unit: N}
  tau: {value: 1.0, unit: W}
kinetic: m*(l_dot^2 + l^2*theta_dot^2)/2
forces:
  # on l: a force; on theta (an angle): an energy, that is a torque
  l: F*l
  theta: F*l + tau
