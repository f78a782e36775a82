# Unmodelled joint friction: viscous up to 2 N·m·s/rad and Coulomb up to 3 N·m per joint, in the
# plant only (the controllers' model has none).
name: friction_sweep
controllers:
  - {name: csmc, type: csmc}
  - {name: osmc, type: osmc}
sweep:
  runs: 400
  sampler: lhs
  parameters:
    plant.viscous: {dist: uniform, low: 0.0, high: 2.0}
    plant.coulomb: {dist: uniform, low: 0.0, high: 3.0}
