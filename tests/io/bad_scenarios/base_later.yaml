# defect: base naming a later controller
controllers:
  - {name: tanh, base: eq29}
  - {name: eq29}
