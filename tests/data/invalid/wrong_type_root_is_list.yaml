# expect: 2:1: error: expected a mapping of keys, got a list
- coordinates
- x
