# expect: 8:7: error: unknown parameter key 'valeu' (did you mean 'value'?)
# expect: 10:6: error: particle 'p' has no 'position'
# expect: 10:16: error: unknown key of particle 'postion' (did you mean 'position'?)
# expect: 10:30: error: unknown key of particle 'colour' (expected mass, position)
# expect: 11:1: error: unknown key 'force' (did you mean 'forces'?)
coordinates: [x]
parameters:
  m: {valeu: 1.0}
particles:
  p: {mass: m, postion: [x], colour: red}
force: {x: 0}
