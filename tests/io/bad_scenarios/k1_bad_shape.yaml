# defect: K1 with a short row
controllers:
  - name: eq29
    K1: [[1, 0], [0]]
