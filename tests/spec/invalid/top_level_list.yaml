# expect: :1: top level must be a mapping, got list
- vehicle: demo
