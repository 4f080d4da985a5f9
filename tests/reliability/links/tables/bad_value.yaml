missions:
  go: {kind: 1, depth: 2.0}
  survey: {kind: 2, depth: deep}
  stop: {kind: 4}
