# defect: controllers as a mapping
controllers: {name: eq29}
