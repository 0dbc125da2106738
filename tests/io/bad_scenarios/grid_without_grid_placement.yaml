# defect: grid given with trajectory placement
controllers:
  - name: eq29
    network: {grid: [2, 2, 2, 2, 2, 2]}
