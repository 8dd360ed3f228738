# expect: 7:27: error: 'y' is not a coordinate or a velocity (expected x, x_dot)
# expect: 7:33: error: 'xdot' is not a coordinate or a velocity (did you mean 'x_dot'?)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
initial: {x: 1, x_dot: 0, y: 2, xdot: 3}
