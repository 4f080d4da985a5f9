missions:
  go: {kind: 1}
  survey: {kind: 2}
  stop: {kind: 4}
aliases:
  go and survey: [go, surveys]
