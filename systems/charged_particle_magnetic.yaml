name: charged_particle_magnetic
title: Charged particle in uniform magnetic and electric fields
description: >-
  A particle of mass m and charge Q in a uniform magnetic field B along z and a uniform electric
  field E along z. The potential is velocity dependent, U = Q (phi - v.A), with the scalar
  potential phi = -E z and the vector potential A = B/2 (-y, x, 0). Expected: the Lorentz force,
  m x'' = Q B y', m y'' = -Q B x', m z'' = Q E; circles at the cyclotron frequency Q B / m; the
  energy function h = T + Q phi is conserved, T + U is not.
coordinates: {x: {unit: m}, y: {unit: m}, z: {unit: m}}
parameters:
  m: {value: 1.0, unit: kg, description: particle mass}
  Q: {value: 0.5, unit: C, description: charge}
  B: {value: 4.0, unit: T, description: magnetic field along z}
  E: {value: 0.2, unit: V/m, description: electric field along z}
particles:
  charge: {mass: m, position: [x, y, z]}
potential: -Q*E*z - Q*B/2*(x*y_dot - y*x_dot)
initial: {x: 1.0, y: 0.0, z: 0.0, x_dot: 0.0, y_dot: 1.0, z_dot: 0.0}
