# defect: network key misspelled
controllers:
  - name: eq29
    network: {centers: 32}
