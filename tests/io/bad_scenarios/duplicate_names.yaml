# defect: two controllers with the same name
controllers:
  - name: eq29
  - {name: eq29, base: eq29}
