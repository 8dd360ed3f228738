# expect: 6:12: error: YAML syntax error: found undefined alias 'spring'
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: *spring
