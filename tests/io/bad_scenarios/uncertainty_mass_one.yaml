# defect: mass spread of 100% (masses could reach zero)
uncertainty: {mass: 1}
controllers:
  - name: eq29
