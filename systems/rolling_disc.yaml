name: rolling_disc
title: Disc rolling down an incline
description: >-
  A uniform disc of mass m and radius R rolls without slipping down a plane inclined at angle
  alpha. s is the distance travelled along the slope; the rolling constraint is eliminated by
  hand, the disc having turned by s/R. Expected: s'' = (2/3) g sin(alpha).
coordinates: {s: {unit: m}}
parameters:
  m: {value: 1.0, unit: kg, description: disc mass}
  R: {value: 0.2, unit: m, description: disc radius}
  alpha: {value: 0.3, unit: rad, description: inclination of the plane}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
definitions:
  x: s*cos(alpha)
  y: -s*sin(alpha)
rigid_bodies:
  disc: {mass: m, position: [x, y], inertia: m*R**2/2, angle: s/R}
potential: m*g*y
initial: {s: 0, s_dot: 0}
