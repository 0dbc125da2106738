# defect: infinite duration
timing: {duration: .inf}
controllers:
  - name: eq29
