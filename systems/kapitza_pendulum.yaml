name: kapitza_pendulum
title: Kapitza pendulum
description: >-
  A simple pendulum whose pivot is driven vertically as a*cos(w*t). For a*w fast enough compared
  with sqrt(g*l) the upright position becomes stable. Expected:
  theta'' = -(g - a w^2 cos(w t)) sin(theta) / l.
coordinates: {theta: {unit: rad}}
parameters:
  m: {value: 1.0, unit: kg, description: bob mass}
  l: {value: 1.0, unit: m, description: rod length}
  a: {value: 0.05, unit: m, description: amplitude of the pivot's motion}
  w: {value: 200.0, unit: rad/s, description: angular frequency of the pivot's motion}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
definitions:
  x: l*sin(theta)
  y: a*cos(w*t) - l*cos(theta)
particles:
  bob: {mass: m, position: [x, y]}
potential: m*g*y
initial: {theta: 3.0, theta_dot: 0}
