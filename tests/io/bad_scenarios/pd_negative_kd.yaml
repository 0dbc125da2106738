# defect: negative PD derivative gain
controllers:
  - name: eq29
  - {name: pd, type: pd, Kp: [300, 200], Kd: [10, -6]}
