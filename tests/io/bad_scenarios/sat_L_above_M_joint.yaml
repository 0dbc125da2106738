# defect: knee above the bound on joint 1 (per-joint form)
controllers:
  - name: eq29
    control_sat:
      - {kind: linear_tanh, M: 12, L: 8}
      - {kind: linear_tanh, M: 8, L: 9}
