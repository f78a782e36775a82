# expect: bad/negative_horizon.yaml:2: simulation.horizon: expected a finite number > 0
simulation: {horizon: -10}
