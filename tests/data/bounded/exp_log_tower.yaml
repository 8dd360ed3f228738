# outcome: derived
coordinates: [x, y]
definitions:
  e: exp(exp(exp(x + y)))
  l: log(1 + log(1 + log(2 + x**2 + y**2)))
particles: {p: {mass: 1, position: [e + l, e*l]}}
potential: e*l
