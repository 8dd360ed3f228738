name: charge_in_changing_field
title: Charge in a changing magnetic field
description: >-
  A charge q of mass m in the x-y plane, in a uniform magnetic field B(t) = B0 + B1 sin(w t)
  along z. With the vector potential A = B(t)/2 (-y, x, 0) and no scalar potential the
  generalized potential is U = -q v.A, which depends on the velocities and on time; the induced
  electric field E = -dA/dt = B'(t)/2 (y, -x, 0) comes with it. Expected (Lorentz force
  q (E + v x B)): m x'' = q (B y' + B' y/2), m y'' = -q (B x' + B' x/2).
coordinates: {x: {unit: m}, y: {unit: m}}
parameters:
  m: {value: 1.0, unit: kg, description: mass}
  q: {value: -1.5, unit: C, positive: false, description: charge}
  B0: {value: 2.0, unit: T, description: steady part of the field}
  B1: {value: 0.5, unit: T, description: amplitude of the field's oscillation}
  w: {value: 3.0, unit: rad/s, description: angular frequency of the field's oscillation}
definitions:
  B: B0 + B1*sin(w*t)
particles:
  charge: {mass: m, position: [x, y]}
potential: -q*B*(x*y_dot - y*x_dot)/2
initial: {x: 1.0, y: 0, x_dot: 0, y_dot: 0.5}
