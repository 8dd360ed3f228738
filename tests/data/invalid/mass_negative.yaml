# expect: 5:14: error: parameter 'm' is the mass of 'block', and a mass must be positive, but its value is -2
# expect: 10:17: error: mass of 'other' is -1 at the parameter values: a mass must be positive
coordinates: [x]
parameters:
  m: {value: -2}
  k: {value: 1, positive: false}
  M: {value: -1, positive: false}
particles:
  block: {mass: m, position: [x]}
  other: {mass: M*k, position: [2*x]}
