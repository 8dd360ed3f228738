# expect: 4:6: error: missing required key of particle 'position'
coordinates: [x]
particles:
  p: {mass: 1}
