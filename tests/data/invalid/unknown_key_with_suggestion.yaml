# expect: 6:1: error: unknown key 'potentail' (did you mean 'potential'?)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potentail: k*x**2/2
