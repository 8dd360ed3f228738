name: double_pendulum
title: Double pendulum (point masses)
description: >-
  Two point masses on massless rigid rods, the second hanging from the first; angles theta1 and
  theta2 are measured from the downward vertical.
coordinates: {theta1: {unit: rad}, theta2: {unit: rad}}
parameters:
  m1: {value: 1.0, unit: kg, description: upper mass}
  m2: {value: 1.0, unit: kg, description: lower mass}
  l1: {value: 1.0, unit: m, description: upper rod length}
  l2: {value: 1.0, unit: m, description: lower rod length}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
definitions:
  x1: l1*sin(theta1)
  y1: -l1*cos(theta1)
  x2: x1 + l2*sin(theta2)
  y2: y1 - l2*cos(theta2)
particles:
  upper: {mass: m1, position: [x1, y1]}
  lower: {mass: m2, position: [x2, y2]}
potential: m1*g*y1 + m2*g*y2
initial: {theta1: 1.5, theta2: 0.5, theta1_dot: 0, theta2_dot: 0}
