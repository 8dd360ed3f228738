name: cartesian_pendulum
title: Pendulum in Cartesian coordinates with a constraint
description: >-
  A simple pendulum described by the bob's Cartesian coordinates x, y and the holonomic
  constraint x^2 + y^2 - l^2 = 0; the multiplier lambda_1 is related to the rod's tension
  (tension = -2 lambda_1 l).
coordinates: {x: {unit: m}, y: {unit: m}}
parameters:
  m: {value: 1.0, unit: kg, description: bob mass}
  l: {value: 1.0, unit: m, description: rod length}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
particles:
  bob: {mass: m, position: [x, y]}
potential: m*g*y
constraints: [x**2 + y**2 - l**2]
initial: {x: 0.6, y: -0.8, x_dot: 0, y_dot: 0}
