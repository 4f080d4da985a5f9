# expect: empty spec file
# nothing here
