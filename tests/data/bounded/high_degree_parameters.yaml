# outcome: derived
coordinates: [x]
parameters: {m: {value: 1}, k: {value: 1}}
particles: {p: {mass: 1, position: [x]}}
potential: x**2*(m**100 + m**50*k**50 + k**100)
