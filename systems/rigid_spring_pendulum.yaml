name: rigid_spring_pendulum
title: Rigid rod and spring pendulum
description: >-
  The variant in the blog post's simulation: the pendulum's string is partly rigid and partly a
  spring. A uniform rod of length a and mass M hangs from the pivot; a massless spring of natural
  length l0 and stiffness k continues it in a straight line (a telescopic sleeve) to a bob of mass
  m. Coordinates: the angle theta from the downward vertical and the extension s of the spring,
  so the bob is at distance a + l0 + s from the pivot.
coordinates: {theta: {unit: rad}, s: {unit: m}}
parameters:
  m: {value: 1.0, unit: kg, description: bob mass}
  M: {value: 0.5, unit: kg, description: rod mass}
  a: {value: 0.6, unit: m, description: length of the rigid rod}
  l0: {value: 0.4, unit: m, description: natural length of the spring}
  k: {value: 60.0, unit: N/m, description: spring stiffness}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
definitions:
  r: a + l0 + s
  x: r*sin(theta)
  y: -r*cos(theta)
rigid_bodies:
  rod: {mass: M, position: [a/2*sin(theta), -a/2*cos(theta)], inertia: M*a**2/12, angle: theta}
particles:
  bob: {mass: m, position: [x, y]}
potential: m*g*y - M*g*a/2*cos(theta) + k*s**2/2
initial: {theta: 0.6, s: 0.1, theta_dot: 0, s_dot: 0}
