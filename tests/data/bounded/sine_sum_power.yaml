coordinates: [a, b, c, d]
particles: {p: {mass: 1, position: [(sin(a) + sin(b) + sin(c) + sin(d))**12, a]}}
potential: 0
