# Actuator-inertia uncertainty down to −90 %: the controllers' (D Hd)⁻¹ = B/Te gains then
# overshoot the plant's real inertia, and some runs diverge. The suite reports them.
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
