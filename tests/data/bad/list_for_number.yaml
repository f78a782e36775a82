# expect: bad/list_for_number.yaml:3: model.m2: expected a number, got a list
model:
  m2: [1.5, 2]
