name: atwood_machine
title: Atwood machine with a massive pulley
description: >-
  Two masses joined by an inextensible string over a pulley of radius R, a uniform disc of mass M
  that turns without the string slipping. The coordinate x is how far m1 has descended.
  Expected: x'' = (m1 - m2) g / (m1 + m2 + M/2).
coordinates: {x: {unit: m}}
parameters:
  m1: {value: 2.0, unit: kg, description: first hanging mass}
  m2: {value: 1.5, unit: kg, description: second hanging mass}
  M: {value: 0.5, unit: kg, description: pulley mass}
  R: {value: 0.1, unit: m, description: pulley radius}
  c: {value: 3.0, unit: m, description: length of the string}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
definitions:
  y1: -x
  y2: x - (c - pi*R)
particles:
  first: {mass: m1, position: [-R, y1]}
  second: {mass: m2, position: [R, y2]}
rigid_bodies:
  pulley: {mass: M, position: [0, 0], inertia: M*R**2/2, angle: x/R}
potential: m1*g*y1 + m2*g*y2
initial: {x: 1.0, x_dot: 0}
