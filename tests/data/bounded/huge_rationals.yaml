# outcome: refused : error: the system gives equations of more than 400,000 tree nodes to print
coordinates: [x, y]
definitions:
  c: 1234567890123456789012345678901234567/9876543210987654321098765432109
  u: (c*x + y/c + 1)**12
particles: {p: {mass: 1, position: [u, c*y]}}
potential: c**3*x**2 + y**2/c
