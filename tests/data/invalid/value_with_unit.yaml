# expect: 6:19: error: value of 'g' is a number followed by a unit ('m/s^2'): the unit belongs in 'unit:' (g: {value: 9.81, unit: m/s^2})
# expect: 7:16: error: value of 'm' is a number followed by a unit ('kg'): the unit belongs in 'unit:' (m: {value: 2, unit: kg})
# expect: 10:22: error: initial value of 'theta' is a number followed by a unit ('rad'): an initial value is a number in the coordinate's unit, declared under 'coordinates' (theta: {unit: ...})
coordinates: [theta]
parameters:
  g: {value: 9.81 m/s^2, unit: m/s^2}
  m: {value: 2*kg}
particles:
  bob: {mass: m, position: [sin(theta), -cos(theta)]}
initial: {theta: 0.5 rad}
potential: -m*g*cos(theta)
