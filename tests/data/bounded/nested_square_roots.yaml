# outcome: refused : error: the system gives equations of more than 100,000 tree nodes to print
coordinates: [x, y]
definitions:
  r1: sqrt(x + y + 1)
  r2: sqrt(r1 + x + 2)
  r3: sqrt(r2 + y + 3)
  r4: sqrt(r3 + x + 4)
  r5: sqrt(r4 + y + 5)
  r6: sqrt(r5 + x + 6)
particles: {p: {mass: 1, position: [r6, r6*x]}}
potential: r6
