# expect: bad/r_not_pd.yaml:3: controllers.0.R.1: expected a finite number > 0, got 0
controllers:
  - {type: osmc, R: [1, 0]}
