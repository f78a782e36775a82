# expect: bad/sweep_missing_field.yaml:4: sweep.parameters.plant.m2: distribution 'uniform' needs 'high'
sweep:
  parameters:
    plant.m2: {dist: uniform, low: 1}
