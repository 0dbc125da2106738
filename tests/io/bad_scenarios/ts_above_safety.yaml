# defect: sample period the controller's safety net rejects
timing: {sample_period: 0.01, plant_step: 0.001}
controllers:
  - name: eq29
    safety: {max_sample_period: 0.005}
