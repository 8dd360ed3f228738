# expect: 7:10: error: 'xx' is not a coordinate: forces are given per coordinate (did you mean 'x'?)
# expect: 7:17: error: 'm' is not a coordinate: forces are given per coordinate (the coordinates are x)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
forces: {xx: 1, m: 2}
