# expect: 2:17: error: 'diff' is reserved: it is a function; choose another name
coordinates: x, diff
kinetic: x_dot**2
