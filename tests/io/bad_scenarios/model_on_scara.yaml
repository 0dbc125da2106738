# defect: model file on an analytic plant
plant: {kind: scara2, model: arm.xml}
controllers:
  - name: eq29
