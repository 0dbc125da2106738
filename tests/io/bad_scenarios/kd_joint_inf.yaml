# defect: an infinite observer gain on joint 0
controllers:
  - name: eq29
    kd: [.inf, 30]
