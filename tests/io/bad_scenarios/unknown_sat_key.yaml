# defect: saturation key misspelled
controllers:
  - name: eq29
    error_sat: {kind: tanh, bound: 0.5}
