# outcome: refused :5:6: error: definition 'w' needs more than 1,000,000 term products to expand
coordinates: [a, b]
definitions:
  s: (sin(a) + cos(b) + 1)**12
  w: (s + sin(a + b))**6
particles: {p: {mass: 1, position: [w, a]}}
potential: 0
