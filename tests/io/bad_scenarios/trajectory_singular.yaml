# defect: path too close to the elbow singularity
trajectory: {kind: infinity, cx: 0.9, a: 0.0, min_abs_sin_q2: 0.9}
controllers:
  - name: eq29
