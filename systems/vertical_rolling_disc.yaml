name: vertical_rolling_disc
title: Vertical disc rolling on a plane
description: >-
  A disc of mass m and radius R stays upright and rolls without slipping on a horizontal plane;
  (x, y) is its contact point, phi the heading and theta the rolling angle. Rolling means
  x_dot = R theta_dot cos(phi) and y_dot = R theta_dot sin(phi), two nonholonomic constraints.
  Expected (Bloch, Nonholonomic Mechanics and Control, 1.4): theta_dot and phi_dot are constant,
  and the contact point runs round a circle of radius R theta_dot / phi_dot.
coordinates: {x: {unit: m}, y: {unit: m}, phi: {unit: rad}, theta: {unit: rad}}
parameters:
  m: {value: 1.0, unit: kg, description: disc mass}
  R: {value: 0.3, unit: m, description: disc radius}
rigid_bodies:
  disc: {mass: m, position: [x, y], inertia: m*R**2/4, angle: phi}   # turning about the vertical
kinetic: m*R**2*theta_dot**2/4   # spinning about its axle
velocity_constraints:
  - x_dot - R*theta_dot*cos(phi)
  - y_dot - R*theta_dot*sin(phi)
initial: {x: 0, y: 0, phi: 0, theta: 0, x_dot: 0.6, y_dot: 0, phi_dot: 0.5, theta_dot: 2.0}
