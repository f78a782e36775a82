# Mass uncertainty: m1, m2 within ±30 % of nominal and a payload of up to 0.5 kg on link 2,
# under the paper's sinusoidal disturbance. The controllers keep the nominal model.
name: mass_sweep
disturbances:
  - {type: sinusoid, amplitude: [2.0, 1.5], frequency: [1.0, 1.0], phase: [0.0, 1.5707963267948966]}
controllers:
  - {name: csmc, type: csmc}
  - {name: osmc, type: osmc}
sweep:
  runs: 500
  sampler: lhs
  parameters:
    plant.m1: {dist: uniform, rel: 0.3}
    plant.m2: {dist: uniform, rel: 0.3}
    plant.payload: {dist: uniform, low: 0.0, high: 0.5}
