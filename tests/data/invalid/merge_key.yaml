# expect: 6:7: error: merge keys ('<<') are not supported: write the keys out
common: &c {mass: m}
coordinates: [x]
parameters: [m]
particles:
  p: {<<: *c, position: [x]}
