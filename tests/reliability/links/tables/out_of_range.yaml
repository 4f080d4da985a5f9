missions:
  go: {kind: 1}
  survey: {kind: 300}
  stop: {kind: 4}
