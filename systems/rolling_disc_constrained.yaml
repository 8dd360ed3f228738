name: rolling_disc_constrained
title: Disc rolling down an incline (rolling as a constraint)
description: >-
  The rolling disc again, but with the distance s and the rotation angle phi as two coordinates
  and the rolling condition s - R phi = 0 as a holonomic constraint; the multiplier lambda_1 is
  the friction force at the contact. Expected: s'' = (2/3) g sin(alpha), phi'' = s''/R.
coordinates: {s: {unit: m}, phi: {unit: rad}}
parameters:
  m: {value: 1.0, unit: kg, description: disc mass}
  R: {value: 0.2, unit: m, description: disc radius}
  alpha: {value: 0.3, unit: rad, description: inclination of the plane}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
definitions:
  x: s*cos(alpha)
  y: -s*sin(alpha)
rigid_bodies:
  disc: {mass: m, position: [x, y], inertia: m*R**2/2, angle: phi}
potential: m*g*y
constraints: [s - R*phi]
initial: {s: 0, phi: 0, s_dot: 0, phi_dot: 0}
