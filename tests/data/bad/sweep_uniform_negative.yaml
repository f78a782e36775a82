# expect: bad/sweep_uniform_negative.yaml:4: sweep.parameters.plant.J1: uniform rel reaches values outside the admissible range
sweep:
  parameters:
    plant.J1: {dist: uniform, rel: 1.2}
