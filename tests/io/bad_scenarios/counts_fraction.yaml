# defect: fractional encoder resolution
plant:
  joint_defaults:
    encoder: {counts_per_rev: 2000.5}
controllers:
  - name: eq29
