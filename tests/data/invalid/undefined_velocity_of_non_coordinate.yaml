# expect: 7:14: error: undefined name 'y_dot' (did you mean 'x_dot'?)
# expect: 8:10: error: 'm_dot' would be a derivative of 'm', which is not a coordinate
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
dissipation: y_dot**2
kinetic: m_dot*x_dot
