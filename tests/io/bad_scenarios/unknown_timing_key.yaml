# defect: timing key misspelled
timing: {duraton: 3}
controllers:
  - name: eq29
