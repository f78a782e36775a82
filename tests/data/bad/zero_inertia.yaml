# expect: bad/zero_inertia.yaml:2: model.J1: expected a finite number > 0, got 0
model: {J1: 0}
