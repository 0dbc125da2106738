# defect: network placement that does not exist
controllers:
  - name: eq29
    network: {placement: random}
