# defect: elbow neither up nor down
trajectory: {elbow: sideways}
controllers:
  - name: eq29
