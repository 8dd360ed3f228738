name: two_particles
title: Two free particles in gravity
description: >-
  Two independent particles in a vertical plane under gravity, the two-particle Lagrangian of the
  blog post (with T kinetic and U potential). Each falls freely: x_i'' = 0 and y_i'' = -g.
coordinates: {x1: {unit: m}, y1: {unit: m}, x2: {unit: m}, y2: {unit: m}}
parameters:
  m1: {value: 1.0, unit: kg, description: mass of the first particle}
  m2: {value: 2.0, unit: kg, description: mass of the second particle}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
particles:
  first: {mass: m1, position: [x1, y1]}
  second: {mass: m2, position: [x2, y2]}
potential: m1*g*y1 + m2*g*y2
initial: {x1: 0, y1: 5, x2: 1, y2: 8, x1_dot: 1, y1_dot: 2, x2_dot: -1, y2_dot: 0}
