# defect: certified bound above 24 V along the trajectory
controllers:
  - name: eq29
    control_sat: {kind: linear_tanh, M: 22.5, L: 8}
    projection: {w_bar: 1.5}
