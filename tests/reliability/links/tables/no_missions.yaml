tasks:
  go: {kind: 1}
