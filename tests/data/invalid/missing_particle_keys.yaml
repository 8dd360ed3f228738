# expect: 4:6: error: particle 'p' has no 'position'
coordinates: [x]
particles:
  p: {mass: 1}
