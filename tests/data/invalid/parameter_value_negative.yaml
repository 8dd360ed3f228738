# expect: 5:6: error: parameter 'm' is positive, but its value is -1 (add 'positive: false' for a parameter that may be zero or negative)
# expect: 6:14: error: parameter 'k' is positive, but its value is 0 (add 'positive: false' for a parameter that may be zero or negative)
coordinates: [x]
parameters:
  m: -1
  k: {value: 0}
  q: {value: -1, positive: false}
kinetic: x_dot**2
