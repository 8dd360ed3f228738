name: cart_pole
title: Cart-pole (inverted pendulum on a cart)
description: >-
  A cart of mass M on a horizontal track carries a uniform pole of mass m and length l, hinged at
  its lower end; theta is the pole's angle from the upward vertical and F a horizontal force
  pushing the cart (zero here: set it to drive the cart).
coordinates: {x: {unit: m}, theta: {unit: rad}}
parameters:
  M: {value: 1.0, unit: kg, description: cart mass}
  m: {value: 0.1, unit: kg, description: pole mass}
  l: {value: 1.0, unit: m, description: pole length}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
  F: {value: 0, unit: N, positive: false, description: horizontal force on the cart}
definitions:
  xp: x + l/2*sin(theta)
  yp: l/2*cos(theta)
particles:
  cart: {mass: M, position: [x, 0]}
rigid_bodies:
  pole: {mass: m, position: [xp, yp], inertia: m*l**2/12, angle: theta}
potential: m*g*yp
forces: {x: F}
initial: {x: 0, theta: 0.2, x_dot: 0, theta_dot: 0}
