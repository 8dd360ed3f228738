# expect: 8:5: error: invalid number (a product needs '*', as in 2*x)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: k*x**2/2
  + m*g*x
  + 2x
