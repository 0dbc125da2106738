# defect: knee equal to the bound
controllers:
  - name: eq29
    error_sat: {kind: linear_tanh, M: 0.5, L: 0.5}
