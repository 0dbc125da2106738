# defect: K1 not symmetric
controllers:
  - name: eq29
    K1: [[1, 0.1], [0.2, 1]]
