# expect: bad/zero_torque_limit.yaml:2: actuator.torque_limit.0: expected a number > 0 (.inf allowed), got 0
actuator: {torque_limit: [0, 10]}
