# expect: 3:11: error: YAML syntax error: expected ',' or ']', but got ':' (while parsing a flow sequence at line 2)
coordinates: [x, y
parameters: [m]
