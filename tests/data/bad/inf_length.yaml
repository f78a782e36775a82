# expect: bad/inf_length.yaml:2: plant.l2: expected a finite number > 0, got inf
plant: {l2: .inf}
