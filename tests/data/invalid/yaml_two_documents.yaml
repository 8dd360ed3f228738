# expect: 6:1: error: a system file holds one YAML document: remove this '---' and what follows, or put the system in a file of its own
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
---
coordinates: [y]
