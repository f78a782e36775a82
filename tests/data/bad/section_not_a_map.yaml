# expect: bad/section_not_a_map.yaml:2: model: expected a map, got '3'
model: 3
