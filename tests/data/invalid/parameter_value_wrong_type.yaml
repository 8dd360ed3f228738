# expect: 6:6: error: expected a number or a mapping {value, description}, got a list
# expect: 7:14: error: expected a number, got a mapping
# expect: 8:17: error: expected true or false, got a number
coordinates: [x]
parameters:
  m: [1]
  k: {value: {v: 1}}
  g: {positive: 2}
kinetic: x_dot**2
