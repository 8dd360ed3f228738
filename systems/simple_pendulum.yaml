name: simple_pendulum
title: Simple pendulum
description: >-
  A point mass m on a massless rigid rod of length l, angle theta from the downward vertical.
  Expected: theta'' = -(g/l) sin(theta).
coordinates: {theta: {unit: rad}}
parameters:
  m: {value: 1.0, unit: kg, description: bob mass}
  l: {value: 1.0, unit: m, description: rod length}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
definitions:
  x: l*sin(theta)
  y: -l*cos(theta)
particles:
  bob: {mass: m, position: [x, y]}
potential: m*g*y
initial: {theta: 1.0, theta_dot: 0}
