# defect: not a boolean
plant: {motors_enabled: maybe}
controllers:
  - name: eq29
