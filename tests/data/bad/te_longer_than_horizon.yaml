# expect: bad/te_longer_than_horizon.yaml:2: simulation.sample_time: Te = 2 s is longer than the horizon 1 s
simulation: {horizon: 1.0, sample_time: 2.0}
