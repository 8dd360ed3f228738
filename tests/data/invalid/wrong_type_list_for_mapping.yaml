# expect: 3:12: error: expected a mapping of particles, got a list
coordinates: [x]
particles: [p, q]
