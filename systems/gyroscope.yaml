name: gyroscope
title: Gyroscope, a disc on a massless axle pivoted at one end
description: >-
  A uniform disc of mass M and radius r spins on a massless axle of length l whose far end is a
  fixed pivot. Tait-Bryan angles ZYX: precession a about the vertical, dip b of the axle below
  the horizontal, spin c about the axle (body x). With the axle horizontal (b = 0) the disc
  precesses steadily at a' = M g l / (I_s c') with I_s = M r^2/2, exactly, without dipping.
coordinates: {a: {unit: rad}, b: {unit: rad}, c: {unit: rad}}
parameters:
  M: {value: 0.5, unit: kg, description: disc mass}
  r: {value: 0.1, unit: m, description: disc radius}
  l: {value: 0.15, unit: m, description: distance from the pivot to the disc centre}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
rigid_bodies:
  disc:
    mass: M
    position: [l*cos(a)*cos(b), l*sin(a)*cos(b), -l*sin(b)]
    orientation: {sequence: ZYX, angles: [a, b, c]}
    inertia: [M*r**2/2, M*r**2/4, M*r**2/4]
potential: -M*g*l*sin(b)
initial: {a: 0, b: 0, c: 0, a_dot: 0.588600, b_dot: 0, c_dot: 500}
