# expect: 7:27: error: '=' is not allowed: give an expression (for a constraint a = b, write a - b)
# expect: 7:37: error: comparisons are not expressions: write 'f' for the constraint f = 0
coordinates: [x, y]
parameters: [m, l]
particles:
  p: {mass: m, position: [x, y]}
constraints: [x**2 + y**2 = l**2, x < y]
