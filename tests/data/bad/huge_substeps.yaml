# expect: bad/huge_substeps.yaml:2: simulation.substeps: expected an integer in [1, 100000]
simulation: {substeps: 100000000}
