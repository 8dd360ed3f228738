# expect: 7:1: error: duplicate key 'potential' (first given at line 6; remove one)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: k*x**2/2
potential: 0
