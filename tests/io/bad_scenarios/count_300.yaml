# defect: more neurons than the capacity
controllers:
  - name: eq29
    network: {count: 300}
