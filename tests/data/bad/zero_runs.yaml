# expect: bad/zero_runs.yaml:2: sweep.runs: expected an integer in [1, 100000000], got '0'
sweep: {runs: 0}
