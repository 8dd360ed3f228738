# expect: 7:27: error: inside [ ] or { } a ',' ends the value, so this expression is cut short: put it in quotes, like 'atan2(y, x)'
# expect: 8:13: error: inside [ ] or { } a ',' ends the value, so this expression is cut short: put it in quotes, like 'atan2(y, x)'
# expect: 9:22: error: inside [ ] or { } a ',' ends the value, so this expression is cut short: put it in quotes, like 'atan2(y, x)'
coordinates: [x, y]
parameters: [m]
particles:
  p: {mass: m, position: [atan2(y, x), 0]}
forces: {x: diff(x, t), y: 1}
constraints: [x - y, atan2(y, x)]
