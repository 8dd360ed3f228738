coordinates: [a, b]
definitions:
  s: (sin(a) + cos(b) + 1)**12
  w: (s + sin(a + b))**6
particles: {p: {mass: 1, position: [w, a]}}
potential: 0
