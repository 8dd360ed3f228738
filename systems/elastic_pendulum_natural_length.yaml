name: elastic_pendulum_natural_length
title: Elastic pendulum with a natural length
description: >-
  A bob of mass m on a massless spring of stiffness k and natural length l0, swinging in a
  vertical plane. Coordinates: the spring's length l and its angle theta from the downward
  vertical. Expected: l'' = l theta'^2 + g cos(theta) - k (l - l0)/m.
coordinates: {l: {unit: m}, theta: {unit: rad}}
parameters:
  m: {value: 1.0, unit: kg, description: bob mass}
  k: {value: 40.0, unit: N/m, description: spring stiffness}
  l0: {value: 1.0, unit: m, description: natural length of the spring}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
definitions:
  x: l*sin(theta)
  y: -l*cos(theta)
particles:
  bob: {mass: m, position: [x, y]}
potential: m*g*y + k*(l - l0)**2/2
initial: {l: 1.3, theta: 0.7, l_dot: 0, theta_dot: 0.5}
