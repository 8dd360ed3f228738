name: differential_drive_robot
title: Differential-drive robot
description: >-
  A two-wheeled robot: the wheels (radius r, each of spin inertia Iw) sit on one axle of track
  2 b, driven by torques tau_r and tau_l; (x, y) is the midpoint of the axle, theta the heading,
  and the chassis (with the wheels' mass, M in all, inertia J about its centre) has its centre
  of mass a distance d ahead of the axle. The wheels roll without slipping and do not slide
  sideways: three velocity constraints. Expected (the reduced equations of a unicycle-type
  robot): with v the forward speed and w = theta_dot, (M + 2 Iw/r^2) v_dot - M d w^2 =
  (tau_r + tau_l)/r and (J + M d^2 + 2 Iw b^2/r^2) w_dot + M d v w = b (tau_r - tau_l)/r.
coordinates:
  x: {unit: m}
  y: {unit: m}
  theta: {unit: rad}
  phi_r: {unit: rad, description: rotation of the right wheel}
  phi_l: {unit: rad, description: rotation of the left wheel}
parameters:
  M: {value: 4.0, unit: kg, description: mass of the robot}
  J: {value: 0.1, unit: kg*m^2, description: inertia of the robot about its centre of mass}
  d: {value: 0.05, unit: m, description: centre of mass ahead of the axle}
  b: {value: 0.15, unit: m, description: half the distance between the wheels}
  r: {value: 0.05, unit: m, description: wheel radius}
  Iw: {value: 0.0005, unit: kg*m^2, description: spin inertia of one wheel}
  tau_r: {value: 0.02, unit: N*m, description: torque on the right wheel}
  tau_l: {value: 0.01, unit: N*m, description: torque on the left wheel}
rigid_bodies:
  chassis: {mass: M, position: [x + d*cos(theta), y + d*sin(theta)], inertia: J, angle: theta}
kinetic: Iw*(phi_r_dot**2 + phi_l_dot**2)/2
forces: {phi_r: tau_r, phi_l: tau_l}
velocity_constraints:
  - -x_dot*sin(theta) + y_dot*cos(theta)                      # no sideways slip
  - x_dot*cos(theta) + y_dot*sin(theta) + b*theta_dot - r*phi_r_dot   # right wheel rolls
  - x_dot*cos(theta) + y_dot*sin(theta) - b*theta_dot - r*phi_l_dot   # left wheel rolls
initial: {x: 0, y: 0, theta: 0, phi_r: 0, phi_l: 0, x_dot: 0, y_dot: 0, theta_dot: 0, phi_r_dot: 0, phi_l_dot: 0}
