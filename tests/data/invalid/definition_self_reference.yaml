# expect: 7:11: error: definition 'r' refers to itself: a definition cannot use its own name
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
definitions:
  r: sqrt(r**2 + x**2)
