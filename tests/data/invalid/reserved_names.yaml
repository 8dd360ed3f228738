# expect: 9:15: error: 'sin' is reserved: it is a function; choose another name
# expect: 9:20: error: 'pi' is reserved: it is a constant; choose another name
# expect: 9:24: error: 'x_dot' is reserved: names ending in '_dot' or '_ddot' are reserved for velocities
# expect: 9:31: error: 'lambda_1' is reserved: names 'lambda_N' are reserved for constraint multipliers
# expect: 10:14: error: 'p_x' is reserved: names starting 'p_' are reserved for generalized momenta
# expect: 10:19: error: 'lambda2' is reserved: names 'lambdaN' print as the constraint multipliers 'lambda_N' (λ₁); choose another
# expect: 10:28: error: 'for' is reserved: it is a Python keyword, and expressions are read as Python syntax; choose another name
# expect: 10:33: error: 'oo' is reserved: SymPy reads it as one of its own objects; choose another
coordinates: [sin, pi, x_dot, lambda_1]
parameters: [p_x, lambda2, for, oo]
kinetic: 1
