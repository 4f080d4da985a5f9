missions:
  go: {name: go, depth: 2.0}
  survey: {name: survey, depth: 5.0}
  stop: {}
