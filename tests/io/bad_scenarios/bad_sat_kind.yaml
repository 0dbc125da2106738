# defect: saturation kind that does not exist
controllers:
  - name: eq29
    error_sat: {kind: sigmoid}
