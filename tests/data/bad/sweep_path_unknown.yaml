# expect: bad/sweep_path_unknown.yaml:4: sweep.parameters.plant.mass2: 'plant.mass2' names no numeric scenario field
sweep:
  parameters:
    plant.mass2: {dist: uniform, low: 1, high: 2}
