# expect: bad/q_not_psd.yaml:3: controllers.0.Q.2: expected a finite number >= 0, got -1
controllers:
  - {type: osmc, Q: [60, 60, -1, 60]}
