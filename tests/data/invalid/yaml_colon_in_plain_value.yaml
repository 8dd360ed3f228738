# expect: 6:15: error: YAML syntax error: mapping values are not allowed here (quote a value that contains ': ')
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: k*x: 2
