# defect: joint key misspelled
plant:
  joints:
    - {damping: 1}
    - {frction: {Fc: 0.5}}
controllers:
  - name: eq29
