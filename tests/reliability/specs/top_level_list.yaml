# expect: :1: top level must be a mapping
# a list, not a mapping
- vehicle: demo
