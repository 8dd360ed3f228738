# expect: 6:15: error: file is not UTF-8 text: byte 0xe9 cannot be decoded (save the file as UTF-8)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: k*xé
