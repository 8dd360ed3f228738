# expect: 6:32: error: undefined name 'foo'
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: &u !!str k*x**2/2 + foo
kinetic: *u
