# expect: bad/fractional_substeps.yaml:2: simulation.substeps: expected an integer
simulation: {substeps: 2.5}
