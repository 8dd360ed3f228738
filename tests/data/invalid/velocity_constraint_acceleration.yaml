# expect: 8:5: error: accelerations like 'x_ddot' cannot appear in a system file (the equations of motion determine them)
# expect: 9:5: error: velocity constraint contains an acceleration (diff() of a velocity); a system file may use coordinates and velocities only
coordinates: [x, y]
parameters: [m]
particles:
  p: {mass: m, position: [x, y]}
velocity_constraints:
  - x_ddot - y_dot
  - diff(y_dot, t) + x_dot
