# defect: controller name with a space
controllers:
  - name: my controller
