# expect: 7:10: error: definitions refer to each other in a cycle (a -> b -> c -> a): write one of them without the others
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
definitions:
  a: x + b
  b: 2*c
  c: a
