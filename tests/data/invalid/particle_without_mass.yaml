# expect: 5:10: error: particle 'block' has no 'mass'
# expect: 7:10: error: rigid body 'wheel' has no 'position'
coordinates: [x]
particles:
  block: {position: [x, 0]}
rigid_bodies:
  wheel: {mass: 1, inertia: 1, angle: x}
