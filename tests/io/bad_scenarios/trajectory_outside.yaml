# defect: path beyond the reach of the arm
trajectory: {kind: infinity, cx: 0.63, a: 0.4}
controllers:
  - name: eq29
