# expect: bad/negative_runs.yaml:2: sweep.runs: expected an integer in [1, 100000000], got '-5'
sweep: {runs: -5}
