# expect: 6:14: error: undefined name 'xx' (did you mean 'x'?)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: k*xx**2/2 + mm
