# outcome: refused :3:37: error: position of 'p' needs more than 1,000,000 term products to expand
coordinates: [a, b, c, d]
particles: {p: {mass: 1, position: [(sin(a) + sin(b) + sin(c) + sin(d))**12, a]}}
potential: 0
