name: shaken_frame_oscillator
title: Oscillator measured in a shaken frame
description: >-
  A mass m on a spring of stiffness k whose anchor shakes as a*cos(w*t); x is the mass's
  displacement from the anchor, so its velocity in the lab is x' - a w sin(w t) and the kinetic
  energy depends explicitly on time. Expected: x'' = a w^2 cos(w t) - k x/m.
coordinates: {x: {unit: m}}
parameters:
  m: {value: 1.0, unit: kg, description: mass}
  k: {value: 4.0, unit: N/m, description: spring stiffness}
  a: {value: 0.3, unit: m, description: amplitude of the anchor's motion}
  w: {value: 1.5, unit: rad/s, description: angular frequency of the anchor's motion}
kinetic: m*(x_dot - a*w*sin(w*t))**2/2
potential: k*x**2/2
initial: {x: 0.2, x_dot: 0}
