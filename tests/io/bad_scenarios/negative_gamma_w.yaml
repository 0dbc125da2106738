# defect: negative adaptation gain
controllers:
  - name: eq29
    Gamma_W: [2, -1]
