name: spherical_pendulum
title: Spherical pendulum
description: >-
  A point mass on a massless rod of length l free to swing in three dimensions: polar angle theta
  from the downward vertical and azimuth phi. The mass matrix is singular at theta = 0, where
  phi is undefined.
coordinates: {theta: {unit: rad}, phi: {unit: rad}}
parameters:
  m: {value: 1.0, unit: kg, description: bob mass}
  l: {value: 1.0, unit: m, description: rod length}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
definitions:
  x: l*sin(theta)*cos(phi)
  y: l*sin(theta)*sin(phi)
  z: -l*cos(theta)
particles:
  bob: {mass: m, position: [x, y, z]}
potential: m*g*z
initial: {theta: 0.8, phi: 0, theta_dot: 0, phi_dot: 2.5}
