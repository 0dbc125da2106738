# defect: a NaN gain
controllers:
  - name: eq29
    kd: .nan
