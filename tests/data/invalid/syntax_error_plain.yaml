# expect: 6:18: error: incomplete expression: nothing follows '/'
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: k*x**2/
