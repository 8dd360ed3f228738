# expect: 6:19: error: unmatched ')'
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: "k * x )"
