name: damped_driven_oscillator
title: Damped driven harmonic oscillator
description: >-
  A mass m on a spring of stiffness k with viscous damping c (Rayleigh dissipation c x'^2/2),
  driven by the force F0 cos(w t). Expected: m x'' + c x' + k x = F0 cos(w t).
coordinates: [x]
parameters:
  m: {value: 1.0, description: mass}
  k: {value: 4.0, description: spring stiffness}
  c: {value: 0.4, description: damping coefficient}
  F0: {value: 1.0, positive: false, description: amplitude of the driving force}
  w: {value: 1.8, description: angular frequency of the driving force}
particles:
  mass: {mass: m, position: [x]}
potential: k*x**2/2
dissipation: c*x_dot**2/2
forces: {x: F0*cos(w*t)}
initial: {x: 0, x_dot: 0}
