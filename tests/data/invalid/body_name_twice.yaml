# expect: 7:3: error: body name 'p' is used twice (first at line 5): rename one
coordinates: [x, phi]
parameters: [m]
particles:
  p: {mass: m, position: [x]}
rigid_bodies:
  p: {mass: m, position: [x], inertia: m, angle: phi}
