name: compound_pendulum_3d
title: Compound pendulum swinging in three dimensions
description: >-
  A rigid plate of mass M hangs from a ball joint at the origin, its centre of mass a distance
  l below the joint along the body z axis; principal moments Ix, Iy, Iz about the centre of
  mass. Tait-Bryan angles XYZ: swing a about the fixed x axis, swing b about the tilted y
  axis, twist c about the body z axis. Small swings have angular frequencies
  sqrt(M g l / (Ix + M l^2)) and sqrt(M g l / (Iy + M l^2)) (Huygens' compound pendulum).
coordinates: {a: {unit: rad}, b: {unit: rad}, c: {unit: rad}}
parameters:
  M: {value: 2.0, unit: kg, description: mass}
  l: {value: 0.3, unit: m, description: distance from the joint to the centre of mass}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
  Ix: {value: 0.06, unit: kg*m^2, description: moment about the body x axis}
  Iy: {value: 0.02, unit: kg*m^2, description: moment about the body y axis}
  Iz: {value: 0.04, unit: kg*m^2, description: moment about the body z axis}
rigid_bodies:
  plate:
    mass: M
    position: [-l*sin(b), l*sin(a)*cos(b), -l*cos(a)*cos(b)]
    orientation: {sequence: XYZ, angles: [a, b, c]}
    inertia: [Ix, Iy, Iz]
potential: -M*g*l*cos(a)*cos(b)
initial: {a: 0.4, b: 0.3, c: 0, a_dot: 0, b_dot: 0, c_dot: 0.5}
