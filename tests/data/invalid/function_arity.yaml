# expect: 9:12: error: atan2() takes 2 arguments, got 1
# expect: 10:10: error: sin() takes 1 argument, got 2
# expect: 11:22: error: diff() differentiates with respect to time only: diff(expr, t)
# expect: 12:25: error: the order of diff() must be 1 or 2
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: atan2(x)
kinetic: sin(x_dot, k)
dissipation: diff(x, m)
forces: {x: 'diff(x, t, 3)'}
