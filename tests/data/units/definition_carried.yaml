# expect: 15:20: error: term 'k*y' of potential has dimension mass*length/time^2 (force); expected energy (mass*length^2/time^2); missing a factor of length?
coordinates:
  theta: {unit: rad}
parameters:
  m: {value: 1.0, unit: kg}
  g: {value: 9.81, unit: m/s^2}
  l: {value: 1.0, unit: cm}
  k: {value: 1.0, unit: N/m}
definitions:
  x: l*sin(theta)
  y: -l*cos(theta)
  h: y - x/2
particles:
  bob: {mass: m, position: [x, h]}
potential: m*g*y + k*y
