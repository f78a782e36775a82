# expect: bad/wrong_vector_length.yaml:2: plant.viscous: expected a list of 2 numbers, got a list of 3
plant: {viscous: [0.1, 0.1, 0.1]}
