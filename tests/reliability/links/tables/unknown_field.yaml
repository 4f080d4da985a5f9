missions:
  go: {kind: 1, depth: 2.0, colour: red}
  survey: {kind: 2}
  stop: {kind: 4}
