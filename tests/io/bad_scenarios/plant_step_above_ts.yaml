# defect: plant step longer than Ts
timing: {sample_period: 0.001, plant_step: 0.002}
controllers:
  - name: eq29
