# expect: 3:1: error: YAML syntax error: found a tab character (indent with spaces, not tabs)
coordinates:
	- x
