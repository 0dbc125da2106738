# defect: sigma_sup that is neither a mode nor a number
controllers:
  - name: eq29
    projection: {sigma_sup: everywhere}
