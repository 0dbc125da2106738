# defect: PD controller without Kp
controllers:
  - name: eq29
  - {name: pd, type: pd, Kd: [1, 1]}
