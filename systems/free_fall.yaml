name: free_fall
title: Free fall
description: >-
  A single particle of mass m moving freely in a vertical plane under gravity; the first example
  of the blog post. Expected: x'' = 0 and y'' = -g.
coordinates: {x: {unit: m}, y: {unit: m}}
parameters:
  m: {value: 1.0, unit: kg, description: particle mass}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
particles:
  ball: {mass: m, position: [x, y]}
potential: m*g*y
initial: {x: 0, y: 10, x_dot: 2, y_dot: 0}
