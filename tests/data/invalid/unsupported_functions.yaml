# expect: 7:12: error: unsupported function 'sinn' (did you mean 'sin'?)
# expect: 8:10: error: unsupported function 'gamma' (the functions are sin, cos, tan, sec, csc, cot, asin, acos, atan, atan2, sinh, cosh, tanh, exp, log, sqrt, Abs, sign and diff)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: sinn(x)
kinetic: gamma(x_dot)
