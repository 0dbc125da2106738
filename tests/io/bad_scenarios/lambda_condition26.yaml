# defect: Lambda below 0.5 (condition 26)
controllers:
  - name: eq29
    Lambda: [46, 0.4]
