# defect: motor key that does not exist
plant:
  joint_defaults:
    motor: {Kv: 0.1}
controllers:
  - name: eq29
