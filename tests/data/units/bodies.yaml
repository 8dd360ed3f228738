# expect: 11:15: error: term 'l' of mass of 'bob' has dimension length; expected mass
# expect: 11:32: error: term 'theta' of position of 'bob' has dimension dimensionless; expected length; missing a factor of length?
# expect: 15:14: error: term 'm*l' of inertia of 'rod' has dimension mass*length; expected moment of inertia (mass*length^2); missing a factor of length?
# expect: 16:12: error: term 'l' of angle of 'rod' has dimension length; expected dimensionless; one factor of length too many?
coordinates: {theta: {unit: rad}}
parameters:
  m: {value: 1.0, unit: kg}
  g: {value: 9.81, unit: m/s^2}
  l: {value: 1.0, unit: m}
particles:
  bob: {mass: l, position: [l, theta]}
rigid_bodies:
  rod:
    mass: m
    inertia: m*l
    angle: l
    position: [l*cos(theta), l*sin(theta)]
potential: m*g*l*sin(theta)
