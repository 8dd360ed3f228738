name: kepler
title: Kepler problem in polar coordinates
description: >-
  A body of mass m attracted by a fixed mass M (gravitational constant G), in plane polar
  coordinates r, phi. Expected: r'' = r phi'^2 - G M / r^2 and phi'' = -2 r' phi' / r.
coordinates: {r: {unit: m}, phi: {unit: rad}}
parameters:
  m: {value: 1.0, unit: kg, description: orbiting mass}
  M: {value: 1.0, unit: kg, description: central mass}
  G: {value: 1.0, unit: m^3/(kg*s^2), description: gravitational constant}
definitions:
  x: r*cos(phi)
  y: r*sin(phi)
particles:
  planet: {mass: m, position: [x, y]}
potential: -G*M*m/r
initial: {r: 1.0, phi: 0, r_dot: 0, phi_dot: 1.2}
