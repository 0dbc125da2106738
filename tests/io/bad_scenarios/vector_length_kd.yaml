# defect: three observer gains for two joints
controllers:
  - name: eq29
    kd: [30, 40, 50]
