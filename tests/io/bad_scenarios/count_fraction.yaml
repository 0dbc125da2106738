# defect: fractional neuron count
controllers:
  - name: eq29
    network: {count: 32.5}
