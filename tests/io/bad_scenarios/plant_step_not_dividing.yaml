# defect: plant step that does not divide Ts
timing: {sample_period: 0.001, plant_step: 0.0003}
controllers:
  - name: eq29
