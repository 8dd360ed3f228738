name: damped_driven_oscillator
title: Damped driven harmonic oscillator
description: >-
  A mass m on a spring of stiffness k with viscous damping c (Rayleigh dissipation c x'^2/2),
  driven by the force F0 cos(w t). Expected: m x'' + c x' + k x = F0 cos(w t).
coordinates: {x: {unit: m}}
parameters:
  m: {value: 1.0, unit: kg, description: mass}
  k: {value: 4.0, unit: N/m, description: spring stiffness}
  c: {value: 0.4, unit: N*s/m, description: damping coefficient}
  F0: {value: 1.0, unit: N, positive: false, description: amplitude of the driving force}
  w: {value: 1.8, unit: rad/s, description: angular frequency of the driving force}
particles:
  mass: {mass: m, position: [x]}
potential: k*x**2/2
dissipation: c*x_dot**2/2
forces: {x: F0*cos(w*t)}
initial: {x: 0, x_dot: 0}
