name: bead_on_rotating_hoop
title: Bead on a rotating hoop
description: >-
  A bead of mass m slides without friction on a circular hoop of radius R that spins about its
  vertical diameter at the constant rate omega (its plane at angle omega*t). theta is the bead's
  angle from the bottom. Expected: theta'' = sin(theta) (omega^2 cos(theta) - g/R).
coordinates: {theta: {unit: rad}}
parameters:
  m: {value: 1.0, unit: kg, description: bead mass}
  R: {value: 0.5, unit: m, description: hoop radius}
  omega: {value: 6.0, unit: rad/s, description: angular velocity of the hoop}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
definitions:
  x: R*sin(theta)*cos(omega*t)
  y: R*sin(theta)*sin(omega*t)
  z: -R*cos(theta)
particles:
  bead: {mass: m, position: [x, y, z]}
potential: m*g*z
initial: {theta: 0.3, theta_dot: 0}
