# expect: 6:32: error: position of 'p' cannot depend on velocities (x_dot)
# expect: 7:19: error: constraint cannot depend on velocities (y_dot)
coordinates: [x, y]
parameters: [m]
particles:
  p: {mass: m, position: [x, y*x_dot]}
constraints: [x - y_dot]
