# defect: plant kind that does not exist
plant: {kind: scara4}
controllers:
  - name: eq29
