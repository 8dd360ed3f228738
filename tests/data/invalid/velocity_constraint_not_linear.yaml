# expect: 8:5: error: velocity constraint is not linear in the velocities (its coefficient of x_dot depends on x_dot): write it as a(q, t)·q̇ + b(q, t)
# expect: 9:5: error: velocity constraint is not linear in the velocities (its coefficient of x_dot depends on y_dot): write it as a(q, t)·q̇ + b(q, t)
coordinates: [x, y]
parameters: [m]
particles:
  p: {mass: m, position: [x, y]}
velocity_constraints:
  - x_dot**2 + y_dot**2 - 1
  - x_dot*y_dot
