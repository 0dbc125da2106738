# defect: negative observer gain
controllers:
  - name: eq29
    kd: -18
