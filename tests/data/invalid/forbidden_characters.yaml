# expect: 7:15: error: '#' cannot appear in an expression (a YAML comment needs a space before '#')
# expect: 8:19: error: '$' cannot appear in an expression (write plain names: theta, not $\theta$)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: k*x#comment
kinetic: x_dot**2 $
