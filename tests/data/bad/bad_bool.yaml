# expect: bad/bad_bool.yaml:3: controllers.0.disturbance_estimate: expected true or false, got 'maybe'
controllers:
  - {type: csmc, disturbance_estimate: maybe}
