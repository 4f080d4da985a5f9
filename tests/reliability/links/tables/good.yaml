missions:
  go: {kind: 1, depth: 2.0}
  survey: {kind: 2, depth: 5.0}
  stop: {kind: 4}
