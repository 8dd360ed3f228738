name: foucault_pendulum
title: Foucault pendulum
description: >-
  A spherical pendulum (polar angle theta from the downward vertical, azimuth phi from east
  towards north) hung in a laboratory that turns with the Earth at the rate Omega about an axis
  at latitude lat. In the laboratory's frame (x east, y north, z up) the Earth's angular velocity
  is W = Omega (0, cos lat, sin lat), and the bob's velocity in an inertial frame is v + W x r:
  the kinetic energy is written with it. The slow turning of the plane of swing (at Omega sin lat)
  comes from the Coriolis terms, linear in Omega.
coordinates: {theta: {unit: rad}, phi: {unit: rad}}
parameters:
  m: {value: 1.0, unit: kg, description: bob mass}
  l: {value: 1.0, unit: m, description: rod length}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
  Omega: {value: 0.5, unit: rad/s, description: rotation rate of the laboratory (exaggerated)}
  lat: {value: 0.85, unit: rad, description: latitude}
definitions:
  x: l*sin(theta)*cos(phi)
  y: l*sin(theta)*sin(phi)
  z: -l*cos(theta)
  # velocity in an inertial frame: the velocity in the laboratory plus W x r
  vx: diff(x, t) + Omega*cos(lat)*z - Omega*sin(lat)*y
  vy: diff(y, t) + Omega*sin(lat)*x
  vz: diff(z, t) - Omega*cos(lat)*x
kinetic: m*(vx^2 + vy^2 + vz^2)/2
potential: m*g*z
initial: {theta: 0.3, phi: 0, theta_dot: 0, phi_dot: 0}
