# defect: controller type that does not exist
controllers:
  - name: eq29
  - {name: lqr, type: lqr}
