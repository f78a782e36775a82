# expect: bad/negative_mass.yaml:2: plant.m2: expected a finite number > 0, got -1.8
plant: {m2: -1.8}
