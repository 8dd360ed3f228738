# outcome: refused :5:6: error: definition 'v' needs more than 1,000,000 term products to expand
coordinates: [a, b, c, d]
definitions:
  u: (a + b + c + d + 1)**12
  v: (sin(a) + cos(b) + sin(c) + cos(d))**12
particles: {p: {mass: 1, position: [u*v, v, u]}}
potential: u*v
