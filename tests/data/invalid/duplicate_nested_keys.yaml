# expect: 5:17: error: duplicate key 'value' (first given at line 5; remove one)
# expect: 7:3: error: duplicate key 'k' (first given at line 6; remove one)
coordinates: [x]
parameters:
  m: {value: 1, value: 2}
  k: 1
  k: 2
kinetic: m*x_dot**2/2
