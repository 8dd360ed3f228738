# expect: 8:12: error: undefined name 'on'
# expect: 9:10: error: undefined name 'true'
# expect: 10:14: error: undefined name 'yes'
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: on
kinetic: true
dissipation: yes
