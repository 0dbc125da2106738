# defect: network without neurons
controllers:
  - name: eq29
    network: {count: 0}
