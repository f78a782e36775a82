# expect: bad/not_a_map.yaml:2: the scenario must be a map of keys, got a list
- 1
- 2
