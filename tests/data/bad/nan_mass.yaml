# expect: bad/nan_mass.yaml:2: model.m1: expected a finite number > 0, got nan
model: {m1: .nan}
