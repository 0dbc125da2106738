# defect: K1 symmetric but indefinite
controllers:
  - name: eq29
    K1: [[1, 2], [2, 1]]
