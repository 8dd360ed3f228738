# outcome: derived, the system is large
coordinates: [x, y]
definitions:
  h: Abs(x - y) + Abs(x + y)*sign(x)
particles: {p: {mass: 1, position: [h, x*Abs(y)]}}
potential: Abs(x)**3 + h**2
