# expect: bad/duplicate_controller_name.yaml:4: controllers.1.name: duplicate controller name 'a'
controllers:
  - {type: csmc, name: a}
  - {type: osmc, name: a}
