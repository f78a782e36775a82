# The paper's nominal case (seed §IV): SPEC defaults, plant = model, no disturbance.
name: paper_nominal
controllers:
  - {name: csmc, type: csmc}
  - {name: osmc, type: osmc}
