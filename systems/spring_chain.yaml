name: spring_chain
title: Chain of three masses and four springs
description: >-
  Three masses on a line joined by springs to each other and to two fixed walls; x1, x2, x3 are
  the displacements from equilibrium. Expected: m1 x1'' = -k1 x1 + k2 (x2 - x1), and so on.
coordinates: {x1: {unit: m}, x2: {unit: m}, x3: {unit: m}}
parameters:
  m1: {value: 1.0, unit: kg, description: first mass}
  m2: {value: 2.0, unit: kg, description: second mass}
  m3: {value: 1.0, unit: kg, description: third mass}
  k1: {value: 10.0, unit: N/m, description: spring between the left wall and the first mass}
  k2: {value: 20.0, unit: N/m, description: spring between the first and second masses}
  k3: {value: 20.0, unit: N/m, description: spring between the second and third masses}
  k4: {value: 10.0, unit: N/m, description: spring between the third mass and the right wall}
particles:
  first: {mass: m1, position: [x1]}
  second: {mass: m2, position: [x2]}
  third: {mass: m3, position: [x3]}
potential: (k1*x1**2 + k2*(x2 - x1)**2 + k3*(x3 - x2)**2 + k4*x3**2)/2
initial: {x1: 0.1, x2: 0, x3: -0.05, x1_dot: 0, x2_dot: 0, x3_dot: 0}
