# defect: a PD gain on a snarc controller
controllers:
  - name: eq29
    Kp: [1, 2]
