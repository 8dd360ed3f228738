name: drag_in_gusting_wind
title: Projectile with drag in a gusting wind
description: >-
  A projectile of mass m under gravity with linear air drag c relative to a horizontal wind
  whose speed varies as u cos(w t): the generalized forces depend on the velocities and on
  time. Expected: x'' = -c (x' - u cos(w t))/m, y'' = -g - c y'/m.
coordinates: {x: {unit: m}, y: {unit: m}}
parameters:
  m: {value: 1.0, unit: kg, description: mass}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
  c: {value: 0.3, unit: kg/s, description: drag coefficient}
  u: {value: 4.0, unit: m/s, description: amplitude of the wind speed}
  w: {value: 2.0, unit: rad/s, description: angular frequency of the gusts}
particles:
  projectile: {mass: m, position: [x, y]}
potential: m*g*y
forces:
  x: -c*(x_dot - u*cos(w*t))
  y: -c*y_dot
initial: {x: 0, y: 0, x_dot: 3.0, y_dot: 5.0}
