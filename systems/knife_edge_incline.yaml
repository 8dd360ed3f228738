name: knife_edge_incline
title: Knife edge (skate) on an inclined plane
description: >-
  A skate of mass m and moment of inertia J about its vertical axis slides on a plane inclined
  at angle alpha; x points down the slope, y across it, phi is the skate's heading. The blade
  cannot move sideways: x_dot sin(phi) - y_dot cos(phi) = 0, a nonholonomic constraint. Expected
  (Neimark and Fufaev; Bloch, Nonholonomic Mechanics and Control, 1.6): from rest with phi = 0
  and phi_dot = omega, phi = omega t, x = g sin(alpha) sin(omega t)^2 / (2 omega^2) and
  y = g sin(alpha) (omega t - sin(omega t) cos(omega t)) / (2 omega^2): the skate does not run
  down the slope but drifts across it.
coordinates: {x: {unit: m}, y: {unit: m}, phi: {unit: rad}}
parameters:
  m: {value: 1.0, unit: kg, description: skate mass}
  J: {value: 0.05, unit: kg*m^2, description: moment of inertia about the vertical axis}
  alpha: {value: 0.3, unit: rad, description: inclination of the plane}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
rigid_bodies:
  skate: {mass: m, position: [x, y], inertia: J, angle: phi}
potential: -m*g*sin(alpha)*x
velocity_constraints:
  - x_dot*sin(phi) - y_dot*cos(phi)   # no sideways slip
initial: {x: 0, y: 0, phi: 0, x_dot: 0, y_dot: 0, phi_dot: 2.0}
