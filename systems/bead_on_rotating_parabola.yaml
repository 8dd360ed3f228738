name: bead_on_rotating_parabola
title: Bead on a rotating parabolic wire
description: >-
  A bead of mass m slides without friction on a wire bent into the parabola z = a r^2, which a
  motor turns about the vertical z axis at the constant rate omega. r is the bead's signed
  distance from the axis. Expected: (1 + 4 a^2 r^2) r'' + 4 a^2 r r'^2 + (2 g a - omega^2) r = 0;
  the energy function h = T2 - T0 + U is conserved, T + U is not (the motor works on the bead).
coordinates: {r: {unit: m}}
parameters:
  m: {value: 1.0, unit: kg, description: bead mass}
  a: {value: 2.0, unit: 1/m, description: curvature of the parabola z = a r^2}
  omega: {value: 5.0, unit: rad/s, description: angular velocity of the wire}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
definitions:
  x: r*cos(omega*t)
  y: r*sin(omega*t)
  z: a*r**2
particles:
  bead: {mass: m, position: [x, y, z]}
potential: m*g*z
initial: {r: 0.3, r_dot: 0}
