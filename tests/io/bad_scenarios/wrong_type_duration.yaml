# defect: a word where a number belongs
timing: {duration: long}
controllers:
  - name: eq29
