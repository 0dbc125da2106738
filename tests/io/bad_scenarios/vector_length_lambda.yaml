# defect: three gains for two joints
controllers:
  - name: eq29
    Lambda: [46, 42, 40]
