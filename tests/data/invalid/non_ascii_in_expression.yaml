# expect: 6:15: error: character '²' (U+00B2) cannot appear in an expression: write '**2'
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: k*x² + m·x
