# expect: bad/syntax_error.yaml:3: YAML syntax error
model: {m1: 0.5
plant: [1, 2
