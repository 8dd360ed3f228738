name: heavy_top
title: Heavy symmetric top (Lagrange top)
description: >-
  A symmetric top of mass M spinning with its tip fixed at the origin, its centre of mass a
  distance l up the symmetry axis. Euler angles ZXZ: precession phi, nutation theta, spin psi.
  Inertia about the centre of mass I1 = I2 and I3. phi and psi are cyclic: p_phi and p_psi
  are conserved, and so is the energy. Expected (Goldstein, section 5.7): T = (I1 + M l^2)/2
  (theta'^2 + phi'^2 sin^2 theta) + I3/2 (psi' + phi' cos theta)^2, U = M g l cos theta.
coordinates: {phi: {unit: rad}, theta: {unit: rad}, psi: {unit: rad}}
parameters:
  M: {value: 1.0, unit: kg, description: mass of the top}
  l: {value: 0.2, unit: m, description: distance from the tip to the centre of mass}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
  I1: {value: 0.01, unit: kg*m^2, description: transverse moment of inertia about the centre of mass}
  I3: {value: 0.004, unit: kg*m^2, description: moment of inertia about the symmetry axis}
rigid_bodies:
  top:
    mass: M
    position: [l*sin(theta)*sin(phi), -l*sin(theta)*cos(phi), l*cos(theta)]
    orientation: {sequence: ZXZ, angles: [phi, theta, psi]}
    inertia: [I1, I1, I3]
potential: M*g*l*cos(theta)
initial: {phi: 0, theta: 0.4, psi: 0, phi_dot: 0, theta_dot: 0, psi_dot: 60}
