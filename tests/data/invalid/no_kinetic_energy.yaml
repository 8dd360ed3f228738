# expect: 2:1: error: the system has no kinetic energy: give 'particles', 'rigid_bodies' or 'kinetic'
coordinates: [x]
potential: x**2
