# expect: bad/bad_name_chars.yaml:3: controllers.0.name: controller names are non-empty and use letters
controllers:
  - {type: csmc, name: ../evil}
