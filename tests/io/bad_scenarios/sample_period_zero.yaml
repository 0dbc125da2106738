# defect: zero sample period
timing: {sample_period: 0}
controllers:
  - name: eq29
