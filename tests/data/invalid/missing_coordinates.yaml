# expect: 2:1: error: missing required key 'coordinates'
parameters: [m]
kinetic: m
