# defect: unclosed flow mapping
timing: {duration: 3
controllers:
  - name: eq29
