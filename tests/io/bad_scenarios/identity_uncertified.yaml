# defect: unsaturated control without allow_uncertified
controllers:
  - name: eq29
    control_sat: {kind: identity}
