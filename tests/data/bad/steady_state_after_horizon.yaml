# expect: bad/steady_state_after_horizon.yaml:2: simulation.steady_state_from: the steady-state window starts at or after the horizon
simulation: {steady_state_from: 12}
