name: atwood_massive_pulley
title: Atwood machine, pulley of moment of inertia I
description: >-
  Two masses joined by an inextensible string over a pulley of radius R and moment of inertia I
  about its axle (the textbook's own notation), turning without the string slipping. The
  coordinate x is how far m1 has descended. Expected: x'' = (m1 - m2) g / (m1 + m2 + I/R^2).
coordinates: {x: {unit: m}}
parameters:
  m1: {value: 2.0, unit: kg, description: first hanging mass}
  m2: {value: 1.5, unit: kg, description: second hanging mass}
  M: {value: 0.5, unit: kg, description: pulley mass}
  I: {value: 0.004, unit: kg*m^2, description: pulley moment of inertia about its axle}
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
  pulley: {mass: M, position: [0, 0], inertia: I, angle: x/R}
potential: m1*g*y1 + m2*g*y2
initial: {x: 1.0, x_dot: 0}
