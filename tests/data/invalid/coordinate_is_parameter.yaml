# expect: 3:14: error: 'm' is already used as a coordinate (line 2)
coordinates: [x, m]
parameters: [m]
kinetic: m*x_dot**2/2
