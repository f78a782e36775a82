# expect: bad/sweep_support_nonphysical.yaml:4: sweep.parameters.plant.m2: normal (unbounded unless min/max are given) reaches values outside the admissible range of plant.m2
sweep:
  parameters:
    plant.m2: {dist: normal, mean: 1.5, std: 0.2}
