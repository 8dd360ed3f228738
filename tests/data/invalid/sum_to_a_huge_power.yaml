# expect: 5:21: error: a sum may be raised to an integer power of at most 12
coordinates: [x]
parameters: [a, b, c]
kinetic: x_dot**2
potential: (a+b+c)**1000
