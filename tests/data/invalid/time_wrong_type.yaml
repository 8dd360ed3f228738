# expect: 2:7: error: expected the name of the time variable, got a list
time: [t]
coordinates: [x]
kinetic: x_dot**2
