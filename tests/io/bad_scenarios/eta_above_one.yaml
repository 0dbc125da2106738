# defect: gearbox efficiency above 1
plant:
  joint_defaults:
    motor: {eta: 1.2}
controllers:
  - name: eq29
