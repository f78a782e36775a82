# Actuator-inertia uncertainty from −90 % to +30 % (J ∈ [0.5, 6.5] kg·m² against a model of 5):
# the controllers' (D Hd)⁻¹ = B/Te gains then overshoot a lighter plant, and many runs diverge.
# The suite reports them, with their sampled inertias.
name: inertia_sweep
controllers:
  - {name: csmc, type: csmc}
  - {name: osmc, type: osmc}
sweep:
  runs: 400
  sampler: lhs
  parameters:
    plant.J1: {dist: uniform, low: 0.5, high: 6.5}
    plant.J2: {dist: uniform, low: 0.5, high: 6.5}
