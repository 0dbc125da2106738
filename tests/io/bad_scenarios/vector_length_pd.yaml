# defect: PD gains of the wrong length
controllers:
  - name: eq29
  - {name: pd, type: pd, Kp: [1, 2, 3], Kd: [1, 1]}
