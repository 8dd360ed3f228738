# expect: 7:6: error: value of 'm' must be a number, not 'heavy'
# expect: 8:14: error: value of 'k' must be a number, not 'true'
# expect: 10:8: error: value of 'c' must be a number, and 'x' is not a parameter with a value
# expect: 11:8: error: value of 'd' must be a number, and 'e' has no value yet (a value may use those given before it)
coordinates: [x]
parameters:
  m: heavy
  k: {value: true}
  g: 2*m
  c: 2*x
  d: 2*e
  e: 1
kinetic: x_dot**2
initial: {x: 2*c}
