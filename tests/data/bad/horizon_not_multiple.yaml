# expect: bad/horizon_not_multiple.yaml:2: simulation.sample_time: the horizon (10 s) is not a whole number of control periods
simulation: {sample_time: 0.03}
