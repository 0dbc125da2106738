# defect: certified bound above 24 V (any input)
controllers:
  - name: eq29
    control_sat: {kind: linear_tanh, M: 20, L: 8}
    projection: {w_bar: 2, sigma_sup: global}
