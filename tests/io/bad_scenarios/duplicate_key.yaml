# defect: the same key twice
controllers:
  - name: eq29
    kd: 18
    kd: 20
