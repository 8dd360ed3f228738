# expect: 7:12: error: YAML tag '!!python/object/apply:os.system' is not allowed (a system file holds only text, lists and mappings: remove the tag)
# expect: 8:10: error: YAML tag '!!python/name:os.system' is not allowed (a system file holds only text, lists and mappings: remove the tag)
coordinates: [x]
parameters: [m, k]
particles:
  p: {mass: m, position: [x]}
potential: !!python/object/apply:os.system [echo pwned]
kinetic: !!python/name:os.system
