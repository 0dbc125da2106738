# defect: base naming no controller
controllers:
  - name: eq29
  - {name: tanh, base: eq30}
