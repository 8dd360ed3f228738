# expect: 1:1: error: file is empty: a system needs at least 'coordinates'
