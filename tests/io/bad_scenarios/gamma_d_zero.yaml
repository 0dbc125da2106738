# defect: gamma_d start value zero
controllers:
  - name: eq29
    gamma_d: {gamma0: 0}
