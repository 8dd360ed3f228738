# The blog post's rigid pendulum: its potential m*g*cos(theta) is a force, not an energy.
name: post_pendulum
coordinates:
  theta: {unit: rad}
parameters:
  m: {value: 1.0, unit: kg}
  g: {value: 9.81, unit: m/s^2}
  l: {value: 1.0, unit: m}
kinetic: m*l^2*theta_dot^2/2
potential: m*g*cos(theta)
