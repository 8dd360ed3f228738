# expect: 11:12: error: term 'm*g*cos(theta)' of potential has dimension mass*length/time^2 (force); expected energy (mass*length^2/time^2); missing a factor of length?
# The blog post's rigid pendulum: U = m g cos(theta) is a force, not an energy (the length is missing).
name: post_pendulum
coordinates:
  theta: {unit: rad}
parameters:
  m: {value: 1.0, unit: kg}
  g: {value: 9.81, unit: m/s^2}
  l: {value: 1.0, unit: m}
kinetic: m*l^2*theta_dot^2/2
potential: m*g*cos(theta)
