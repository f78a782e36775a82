# expect: bad/csmc_with_osmc_key.yaml:3: controllers.0.Q: unknown key 'Q'
controllers:
  - {type: csmc, Q: [1, 1, 1, 1]}
