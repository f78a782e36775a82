# Every controller variant of SPEC §4 on the disturbed case: CSMC with sign and sat switching,
# OSMC (equivalent law) with and without the disturbance estimate, the paper's literal eq. (42)
# law with a switching gain of 30, and the three gain schedules.
name: variants
plant: {m2: 1.8}
disturbances:
  - {type: sinusoid, amplitude: [2.0, 1.5], frequency: [1.0, 1.0], phase: [0.0, 1.5707963267948966]}
controllers:
  - {name: csmc_sign, type: csmc, switching: sign, switching_gain: [0.5, 0.5]}
  - {name: csmc_sat, type: csmc, switching: sat, switching_gain: [0.5, 0.5], boundary_layer: 0.05}
  - {name: osmc, type: osmc}
  - {name: osmc_no_estimate, type: osmc, disturbance_estimate: false}
  - {name: osmc_eq42, type: osmc, law: seed_eq42, switching_gain: [30, 30], switching: sat,
     boundary_layer: 0.05}
  - {name: osmc_fixed_final, type: osmc, gain_schedule: fixed_final}
  - {name: osmc_finite_horizon, type: osmc, gain_schedule: finite_horizon}
