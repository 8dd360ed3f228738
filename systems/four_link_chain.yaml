name: four_link_chain
title: Four-link pendulum chain (point masses)
description: >-
  Four point masses on massless rigid rods, each hanging from the one above; the angles theta1 to
  theta4 are measured from the downward vertical. Its accelerations are too large to print, so
  the equations are given in mass-matrix form M q'' = F, the matrix entry by entry.
coordinates: {theta1: {unit: rad}, theta2: {unit: rad}, theta3: {unit: rad}, theta4: {unit: rad}}
parameters:
  m1: {value: 1.0, unit: kg, description: first mass (top)}
  m2: {value: 1.0, unit: kg, description: second mass}
  m3: {value: 1.0, unit: kg, description: third mass}
  m4: {value: 1.0, unit: kg, description: fourth mass (bottom)}
  l1: {value: 1.0, unit: m, description: first rod length}
  l2: {value: 1.0, unit: m, description: second rod length}
  l3: {value: 1.0, unit: m, description: third rod length}
  l4: {value: 1.0, unit: m, description: fourth rod length}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
definitions:
  x1: l1*sin(theta1)
  y1: -l1*cos(theta1)
  x2: x1 + l2*sin(theta2)
  y2: y1 - l2*cos(theta2)
  x3: x2 + l3*sin(theta3)
  y3: y2 - l3*cos(theta3)
  x4: x3 + l4*sin(theta4)
  y4: y3 - l4*cos(theta4)
particles:
  bob1: {mass: m1, position: [x1, y1]}
  bob2: {mass: m2, position: [x2, y2]}
  bob3: {mass: m3, position: [x3, y3]}
  bob4: {mass: m4, position: [x4, y4]}
potential: m1*g*y1 + m2*g*y2 + m3*g*y3 + m4*g*y4
initial: {theta1: 0.4, theta2: 0.3, theta3: 0.2, theta4: 0.1, theta1_dot: 0, theta2_dot: 0,
  theta3_dot: 0, theta4_dot: 0}
