# expect: 6:14: error: undefined name 'y_dot' (did you mean 'x_dot'?)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
dissipation: y_dot**2
