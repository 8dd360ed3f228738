# expect: 2:15: error: 'θ' is not a valid name (an ASCII letter, then letters, digits or '_'): write 'theta'
coordinates: [θ]
kinetic: 1
