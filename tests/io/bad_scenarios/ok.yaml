# A valid scenario: the defects of the cases using it come from the command line.
controllers:
  - name: eq29
