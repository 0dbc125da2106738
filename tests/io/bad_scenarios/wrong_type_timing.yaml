# defect: timing as a list
timing: [0.001, 60]
controllers:
  - name: eq29
