# expect: bad/zero_sample_time.yaml:2: simulation.sample_time: expected a finite number > 0
simulation: {sample_time: 0}
