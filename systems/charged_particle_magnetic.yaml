name: charged_particle_magnetic
title: Charged particle in crossed magnetic and electric fields
description: >-
  A particle of mass m and charge Q moving in the plane z = 0, in a uniform magnetic field B
  along z and a uniform electric field E along y. The potential is velocity dependent,
  U = Q (phi - v.A), with the scalar potential phi = -E y and the vector potential
  A = B/2 (-y, x, 0). Expected: the Lorentz force, m x'' = Q B y', m y'' = Q E - Q B x'; from
  rest, a cycloid x = (E/B)(t - sin(w t)/w), y = (E/(B w))(1 - cos(w t)) at the cyclotron
  frequency w = Q B / m, drifting along x at E/B; the energy function h = T + Q phi is conserved,
  T + U is not.
coordinates: {x: {unit: m}, y: {unit: m}}
parameters:
  m: {value: 1.0, unit: kg, description: particle mass}
  Q: {value: 0.5, unit: C, description: charge}
  B: {value: 4.0, unit: T, description: magnetic field along z}
  E: {value: 2.0, unit: V/m, description: electric field along y}
particles:
  charge: {mass: m, position: [x, y]}
potential: -Q*E*y - Q*B/2*(x*y_dot - y*x_dot)
initial: {x: 0.0, y: 0.0, x_dot: 0.0, y_dot: 0.0}
