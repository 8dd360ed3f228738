# expect: 5:32: error: incomplete expression: nothing follows '+'
coordinates: [x, y]
parameters: [m]
particles:
  p: {mass: m, position: [x, y +]}
