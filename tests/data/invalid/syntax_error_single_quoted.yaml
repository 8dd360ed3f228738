# expect: 6:21: error: syntax error in expression at '*'
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: 'k * (x +* 2)'
