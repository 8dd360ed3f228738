name: chaplygin_sled
title: Chaplygin sled
description: >-
  A rigid body on a horizontal plane, resting on a knife edge at the point (x, y) and on
  frictionless supports elsewhere; its centre of mass lies a distance a ahead of the contact
  point along the blade, at heading theta. The blade cannot slip sideways:
  -x_dot sin(theta) + y_dot cos(theta) = 0. x and y are cyclic, but their momenta are not
  conserved (the constraint force acts along them); the energy is. Expected (Chaplygin 1911;
  Bloch 1.7): with v the speed along the blade and w = theta_dot, v_dot = a w^2 and
  (J + m a^2) w_dot = -m a v w, so the sled turns less and less and ends up moving straight.
coordinates: {x: {unit: m}, y: {unit: m}, theta: {unit: rad}}
parameters:
  m: {value: 2.0, unit: kg, description: sled mass}
  J: {value: 0.3, unit: kg*m^2, description: moment of inertia about the centre of mass}
  a: {value: 0.4, unit: m, description: distance from the contact point to the centre of mass}
rigid_bodies:
  sled: {mass: m, position: [x + a*cos(theta), y + a*sin(theta)], inertia: J, angle: theta}
velocity_constraints:
  - -x_dot*sin(theta) + y_dot*cos(theta)   # the blade does not slip sideways
initial: {x: 0, y: 0, theta: 0, x_dot: 1.0, y_dot: 0, theta_dot: 1.5}
