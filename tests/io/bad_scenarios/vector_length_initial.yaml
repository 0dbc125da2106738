# defect: one initial angle for two joints
initial: {q: [0.1]}
controllers:
  - name: eq29
