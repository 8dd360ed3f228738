name: elastic_pendulum
title: Elastic pendulum
description: >-
  A bob of mass m on a massless spring of stiffness k (natural length zero), swinging in a
  vertical plane; the worked example of the blog post, with its potential U = m g y + k l^2/2.
coordinates: {l: {unit: m}, theta: {unit: rad}}
parameters:
  m: {value: 1.0, unit: kg, description: bob mass}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
  k: {value: 40.0, unit: N/m, description: spring stiffness}
definitions:
  x: l*sin(theta)
  y: -l*cos(theta)
particles:
  bob: {mass: m, position: [x, y]}
potential: m*g*y + k*l**2/2
initial: {l: 1.2, theta: 0.5, l_dot: 0, theta_dot: 0}
