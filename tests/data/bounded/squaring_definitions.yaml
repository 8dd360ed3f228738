# outcome: refused :11:7: error: definition 'd7' needs more than 1,000,000 term products to expand
coordinates: [x, y]
definitions:
  d0: x + y + 1
  d1: d0**2 + x
  d2: d1**2 + x
  d3: d2**2 + x
  d4: d3**2 + x
  d5: d4**2 + x
  d6: d5**2 + x
  d7: d6**2 + x
  d8: d7**2 + x
particles: {p: {mass: 1, position: [d8, y]}}
potential: 0
