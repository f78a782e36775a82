# The paper's disturbed case (SPEC §5): the sinusoidal torque disturbance [2 sin 2πt; 1.5 cos 2πt]
# on a plant whose distal mass is 20 % heavier than the controllers' model.
name: paper_disturbed
plant: {m2: 1.8}
disturbances:
  - {type: sinusoid, amplitude: [2.0, 1.5], frequency: [1.0, 1.0], phase: [0.0, 1.5707963267948966]}
controllers:
  - {name: csmc, type: csmc}
  - {name: osmc, type: osmc}
