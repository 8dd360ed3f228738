# expect: 7:14: error: accelerations like 'x_ddot' cannot appear in a system file (the equations of motion determine them)
# expect: 8:14: error: dissipation contains an acceleration (diff() of a velocity); a system file may use coordinates and velocities only
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: m*x_ddot*x
dissipation: diff(x_dot, t)**2
