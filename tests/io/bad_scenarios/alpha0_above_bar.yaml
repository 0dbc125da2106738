# defect: initial alpha above its bound
controllers:
  - name: eq29
    projection: {alpha_bar: 1, alpha0: 2}
