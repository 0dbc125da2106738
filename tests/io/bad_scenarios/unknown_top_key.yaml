# defect: top-level key misspelled
name: x
controlers:
  - name: eq29
