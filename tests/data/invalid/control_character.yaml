# expect: 6:15: error: character U+001B is not allowed in a YAML file (not printable)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: k*x[0m
