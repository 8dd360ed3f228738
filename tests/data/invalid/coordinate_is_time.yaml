# expect: 2:15: error: 't' is the time variable: choose another name, or name the time otherwise with 'time: ...'
coordinates: [t]
kinetic: t_dot**2/2
