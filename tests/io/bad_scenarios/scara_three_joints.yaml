# defect: three joints on a 2-link arm
plant:
  joints: [{damping: 1}, {damping: 1}, {damping: 1}]
controllers:
  - name: eq29
