# defect: negative sample period
timing: {sample_period: -0.001}
controllers:
  - name: eq29
