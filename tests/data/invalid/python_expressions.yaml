# expect: 12:23: error: quotes cannot appear inside an expression
# expect: 13:10: error: attribute access ('.') not allowed in an expression
# expect: 14:15: error: only named functions can be called, like sin(x)
# expect: 15:14: error: indexing ('[...]') not allowed in an expression
# expect: 16:16: error: 'if ... else' not allowed in an expression
# expect: 16:35: error: unsupported operator '//' (use + - * / ** or ^)
# expect: 16:43: error: unsupported operator 'not' (use + - * / ** or ^)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: __import__('os').system('echo pwned')
kinetic: x.real
dissipation: '(lambda: x)()'
forces: {x: '[x][0]'}
constraints: ['x if x else 1', 'x // 2', 'not x']
