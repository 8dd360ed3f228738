name: free_asymmetric_body
title: Free asymmetric rigid body (the tumbling book)
description: >-
  A rigid body with three different principal moments I1 < I2 < I3, free of torques, its centre
  of mass at rest. Euler angles ZXZ (phi, theta, psi); in body axes the angular velocity is
  (theta' cos psi + phi' sin theta sin psi, phi' sin theta cos psi - theta' sin psi,
  psi' + phi' cos theta), and the Euler-Lagrange equations are Euler's equations
  I1 w1' = (I2 - I3) w2 w3 and cyclic, in disguise. The initial spin is about the
  intermediate axis (body y, along the fixed Z axis), slightly perturbed: simulate it and
  watch the spin flip over and back (the intermediate-axis, or tennis-racket, instability).
coordinates: {phi: {unit: rad}, theta: {unit: rad}, psi: {unit: rad}}
parameters:
  M: {value: 1.0, unit: kg, description: mass}
  I1: {value: 1.0, unit: kg*m^2, description: smallest principal moment (body x)}
  I2: {value: 2.0, unit: kg*m^2, description: intermediate principal moment (body y)}
  I3: {value: 3.0, unit: kg*m^2, description: largest principal moment (body z)}
rigid_bodies:
  book:
    mass: M
    position: [0, 0, 0]
    orientation: {sequence: ZXZ, angles: [phi, theta, psi]}
    inertia: [I1, I2, I3]
initial: {phi: 0, theta: pi/2, psi: 0, phi_dot: 2, theta_dot: 0.01, psi_dot: 0}
