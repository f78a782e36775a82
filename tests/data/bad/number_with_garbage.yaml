# expect: bad/number_with_garbage.yaml:2: model.m1: expected a number, got '0.5kg'
model: {m1: 0.5kg}
