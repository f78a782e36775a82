# expect: bad/negative_friction.yaml:2: plant.viscous.1: expected a finite number >= 0, got -0.1
plant: {viscous: [0.1, -0.1]}
