# outcome: refused :3:38: error: definition 'b' needs more than 1,000,000 term products to expand
coordinates: [x, y]
definitions: {a: (x + y + 1)**12, b: (a + x)**12}
particles: {p: {mass: 1, position: [b, y]}}
potential: x**2 + y**2
