name: rolling_disc_3d
title: Rolling disc with a lean angle
description: >-
  The classic rolling disc: a uniform thin disc of mass m and radius r rolls without slipping
  on a horizontal plane and may lean. (x, y) is the contact point, psi the heading (yaw), theta
  the lean from the vertical and phi the spin about the disc's axis (body-fixed Z, X, Y
  rotations). No slip at the contact: x_dot = r phi_dot cos(psi), y_dot = r phi_dot sin(psi).
  Checked against sympy.physics.mechanics' KanesMethod with dependent speeds. Expected (Routh;
  Neimark and Fufaev): rolling upright is stable exactly when phi_dot^2 > g/(3 r).
coordinates: {x: {unit: m}, y: {unit: m}, psi: {unit: rad}, theta: {unit: rad}, phi: {unit: rad}}
parameters:
  m: {value: 1.0, unit: kg, description: disc mass}
  r: {value: 0.2, unit: m, description: disc radius}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
rigid_bodies:
  disc:
    mass: m
    position: [x + r*sin(theta)*sin(psi), y - r*sin(theta)*cos(psi), r*cos(theta)]
    orientation: {sequence: ZXY, angles: [psi, theta, phi]}
    inertia: [m*r**2/4, m*r**2/2, m*r**2/4]   # the disc's axis is the body y axis
potential: m*g*r*cos(theta)
velocity_constraints:
  - x_dot - r*phi_dot*cos(psi)
  - y_dot - r*phi_dot*sin(psi)
initial:
  {x: 0, y: 0, psi: 0, theta: 0.1, phi: 0, x_dot: 1.0, y_dot: 0, psi_dot: 0.5, theta_dot: 0, phi_dot: 5.0}
