name: double_rod_pendulum
title: Double pendulum of two uniform rods
description: >-
  Two uniform rods (a compound double pendulum): the first of mass m1 and length a1 hinged at the
  pivot, the second of mass m2 and length a2 hinged at the end of the first. Angles from the
  downward vertical; each rod has inertia m a^2/12 about its centre.
coordinates: {theta1: {unit: rad}, theta2: {unit: rad}}
parameters:
  m1: {value: 1.0, unit: kg, description: mass of the upper rod}
  m2: {value: 0.8, unit: kg, description: mass of the lower rod}
  a1: {value: 1.0, unit: m, description: length of the upper rod}
  a2: {value: 0.7, unit: m, description: length of the lower rod}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
definitions:
  x1: a1/2*sin(theta1)
  y1: -a1/2*cos(theta1)
  x2: a1*sin(theta1) + a2/2*sin(theta2)
  y2: -a1*cos(theta1) - a2/2*cos(theta2)
rigid_bodies:
  upper: {mass: m1, position: [x1, y1], inertia: m1*a1**2/12, angle: theta1}
  lower: {mass: m2, position: [x2, y2], inertia: m2*a2**2/12, angle: theta2}
potential: m1*g*y1 + m2*g*y2
initial: {theta1: 1.2, theta2: -0.4, theta1_dot: 0, theta2_dot: 1}
