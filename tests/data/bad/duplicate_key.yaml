# expect: bad/duplicate_key.yaml:4: model.m1: duplicate key 'm1'
model:
  m1: 0.5
  m1: 0.6
