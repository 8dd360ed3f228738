name: bead_on_rotating_wire
title: Bead sliding with friction on a rotating wire
description: >-
  A bead of mass m on a straight horizontal wire through the origin that turns at the constant
  rate omega: the constraint x sin(omega t) - y cos(omega t) = 0 moves with time. Viscous
  friction c acts on the bead's sliding speed along the wire, r' = x' cos(omega t) +
  y' sin(omega t) (the definition slide), through the Rayleigh function c r'^2/2. Expected along the wire:
  r'' = omega^2 r - c r'/m, and the multiplier is the normal force, lambda_1 = -2 m omega r'.
coordinates: {x: {unit: m}, y: {unit: m}}
parameters:
  m: {value: 1.0, unit: kg, description: bead mass}
  omega: {value: 2.0, unit: rad/s, description: angular velocity of the wire}
  c: {value: 0.5, unit: kg/s, description: friction coefficient along the wire}
definitions:
  slide: x_dot*cos(omega*t) + y_dot*sin(omega*t)
particles:
  bead: {mass: m, position: [x, y]}
dissipation: c*slide**2/2
constraints:
  - x*sin(omega*t) - y*cos(omega*t)
initial: {x: 0.5, y: 0, x_dot: 0.1, y_dot: 1.0}
