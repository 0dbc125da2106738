# defect: controller without a name
controllers:
  - {type: snarc, kd: 18}
