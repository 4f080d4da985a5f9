missions:
  go: {kind: 1}
  stop: {kind: 4}
