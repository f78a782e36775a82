# expect: bad/sweep_grid_wrong_dist.yaml:5: sweep.parameters.plant.m2.dist: sampler 'grid' takes only 'grid' distributions
sweep:
  sampler: grid
  parameters:
    plant.m2: {dist: uniform, low: 1, high: 2}
