name: particle_on_cone
title: Particle on a cone
description: >-
  A particle slides without friction on the inside of a cone with its apex down and its axis
  vertical, half-angle alpha. r is the distance from the apex along the surface and phi the
  azimuth. Expected: r'' = r phi'^2 sin(alpha)^2 - g cos(alpha).
coordinates: {r: {unit: m}, phi: {unit: rad}}
parameters:
  m: {value: 1.0, unit: kg, description: particle mass}
  alpha: {value: 0.5, unit: rad, description: half-angle of the cone}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
definitions:
  rho: r*sin(alpha)
  x: rho*cos(phi)
  y: rho*sin(phi)
  z: r*cos(alpha)
particles:
  particle: {mass: m, position: [x, y, z]}
potential: m*g*z
initial: {r: 1.0, phi: 0, r_dot: 0, phi_dot: 3.0}
