# defect: negative diagonal entry of K1
controllers:
  - name: eq29
    K1: [0.32, -0.15]
