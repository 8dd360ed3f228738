# expect: 5:56: error: unknown key of rigid body 'angel' (did you mean 'angle'?)
coordinates: [phi]
parameters: [M, a]
rigid_bodies:
  rod: {mass: M, position: [0, 0], inertia: M*a**2/12, angel: phi}
