# defect: a zero observer gain on joint 1
controllers:
  - name: eq29
    kd: [30, 0]
