# expect: 7:4: error: velocity constraint does not involve any velocity: a constraint f(q, t) = 0 on the coordinates alone belongs under 'constraints'
coordinates: [x, y]
parameters: [m]
particles:
  p: {mass: m, position: [x, y]}
velocity_constraints:
  [x_dot*y - x_dot*y + x - y]
