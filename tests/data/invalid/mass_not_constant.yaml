# expect: 6:13: error: mass of 'p' must be constant (numbers and parameters), but it depends on x
# expect: 7:13: error: mass of 'q' must be positive, got -m
coordinates: [x]
parameters: [m]
particles:
  p: {mass: m*x, position: [x]}
  q: {mass: -m, position: [x]}
